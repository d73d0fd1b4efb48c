"""The coordinator's side of the barrier (the plant, or the player re-driving a controller):
which participants it admits, at which ticks it announces, what a tick waits for, and whom a
lockstep timeout declares absent (docs/lockstep.md).

Admission: a participant is admitted when it is ready (all its own endpoints matched towards the
participants it knows) and every participant it exchanges messages with knows it, both ways; the
coordinator starts once all the participants it was told to expect can be admitted together.
Ticks: the coordinator announces at every tick of an admitted participant, and at each one waits
until every participant ticking there has announced it and the commands announced for its
inputs are held. At the last tick it also waits for the readers that never tick (the recorder)
to announce that they hold everything announced over the run.
Flow control: a reader that never ticks reports how far it has read (the coordinator's latest
tick it has taken); the coordinator waits at any tick more than READER_LAG_TICKS of its own
ticks ahead of that, so that the reader's backlog stays within the graph's QoS history and a slow
recorder loses nothing. Waiting only paces the run: what is computed does not change.
"""
from .ledger import Ledger
from .protocol import ALL_TOPICS, READER_LAG_TICKS, RosterEntry


class Coordinator:
    def __init__(self, name, instance, inputs, outputs, period_ns, expected=(), reader_lag_ns=None):
        """`reader_lag_ns`: how far a reader that never ticks may fall behind (default
        READER_LAG_TICKS periods)."""
        self.name, self.instance = name, instance
        self.inputs, self.outputs = list(inputs), list(outputs)
        self.period_ns = int(period_ns)
        self.expected = set(expected)
        self.ledger = Ledger(name)
        self.roster = {}            # name -> RosterEntry
        self.absent = {}            # name -> announcements heard when it was declared absent
        self.started = False
        self.reader_lag_ns = READER_LAG_TICKS * self.period_ns if reader_lag_ns is None \
            else int(reader_lag_ns)

    def on_announcement(self, a):
        return self.ledger.update(a)

    def peers(self):
        return sorted(self.ledger.latest)

    def required_matches(self):
        need = {t: len(self.ledger.producers(t)) for t in self.inputs}
        for t in self.outputs:
            need[t] = len(self.ledger.readers(t))
        return need

    def roster_entries(self):
        return tuple(self.roster[n] for n in sorted(self.roster))

    # -- admission -----------------------------------------------------------------------------
    def start(self, self_ready):
        """At start-up: admit everyone from t = 0 once every expected participant can be admitted
        (True then)."""
        group = self._admissible(self_ready)
        if not self.expected <= group:
            return False
        for name in group:
            self._admit(name, 0)
        self.started = True
        return True

    def admit(self, t_ns, self_ready):
        """During the run: admit whoever can be, from its first tick at or after t_ns; returns the
        names admitted."""
        group = self._admissible(self_ready)
        for name in group:
            self._admit(name, t_ns)
        return sorted(group)

    def _admit(self, name, t_ns):
        a = self.ledger.latest[name]
        since = t_ns
        if a.period_ns > 0 and t_ns % a.period_ns:
            since = t_ns + a.period_ns - t_ns % a.period_ns
        self.roster[name] = RosterEntry(name, a.instance, since)

    def _admissible(self, self_ready):
        if not self_ready:
            return set()
        # one declared absent comes back only once heard again (not on its stale announcement)
        group = {n for n in self.ledger.latest if n not in self.roster and
                 self.ledger.heard[n] > self.absent.get(n, 0)}
        changed = True
        while changed:
            changed = False
            for name in sorted(group):
                if not self._acceptable(name, set(self.roster) | group):
                    group.discard(name)
                    changed = True
        return group

    def _acceptable(self, name, pool):
        a = self.ledger.latest[name]
        if not a.ready:
            return False
        if self._linked(a, self.inputs, self.outputs) and self.name not in a.peers:
            return False
        for other in pool - {name}:
            b = self.ledger.latest.get(other)
            if b is None or not self._linked(a, b.inputs, b.outputs):
                continue
            if other not in a.peers or name not in b.peers or not b.ready:
                return False
        return True

    @staticmethod
    def _linked(a, inputs, outputs):
        """True when `a` and a participant with these inputs and outputs exchange messages;
        ALL_TOPICS among inputs (the recorder) reads whatever the other publishes."""
        return bool(set(a.outputs) & set(inputs) or set(a.inputs) & set(outputs)
                    or (ALL_TOPICS in a.inputs and outputs) or (ALL_TOPICS in inputs and
                                                                a.outputs))

    # -- ticks ---------------------------------------------------------------------------------
    def announces_at(self, t_ns):
        """True when an admitted participant has a tick at t_ns."""
        for name, entry in self.roster.items():
            a = self.ledger.latest.get(name)
            period = a.period_ns if a is not None else 0
            if period > 0 and t_ns >= entry.since_ns and t_ns % period == 0:
                return True
        return False

    def readers_behind(self, t_ns):
        """True when a reader that never ticks has read less than t_ns - reader_lag_ns."""
        return any(self._reader_late(name, t_ns, False) for name in self.roster)

    def _reader_late(self, name, t_ns, final):
        a = self.ledger.latest.get(name)
        if a is None or a.period_ns > 0 or not a.inputs:
            return False
        if final:
            return not (a.final and a.stamp_ns >= t_ns)
        return a.stamp_ns < t_ns - self.reader_lag_ns

    def waiting(self, t_ns, lo_ns, held, final=False):
        """(participants that have not announced tick t_ns, input topics short of the messages
        announced for (lo_ns, t_ns]); `held(topic, lo, hi)` counts what the coordinator holds;
        `final`: the run's last tick, which the readers that never tick announce too (before
        it, they are waited for only when too far behind)."""
        late = []
        for name, entry in sorted(self.roster.items()):
            a = self.ledger.latest.get(name)
            period = a.period_ns if a is not None else 0
            if period > 0:
                if t_ns >= entry.since_ns and t_ns % period == 0 and \
                        not self.ledger.reached(name, entry.instance, t_ns):
                    late.append(name)
            elif self._reader_late(name, t_ns, final):
                late.append(name)
        short = []
        for topic in self.inputs:
            producers = {n: self.roster[n].instance
                         for n in self.ledger.producers(topic, self.roster)
                         if self.roster[n].since_ns <= t_ns}
            if held(topic, lo_ns, t_ns) < self.ledger.expected(topic, lo_ns, t_ns, producers):
                short.append(topic)
        return late, short

    def timeout(self, late):
        """A tick waited too long: declare absent the late participants that are not waiting on
        another late one (the dead, not the blocked), and return their names."""
        late = [n for n in late if n in self.roster]
        blocked = set()
        for name in late:
            a = self.ledger.latest.get(name)
            for other in late:
                b = self.ledger.latest.get(other)
                if other != name and a is not None and b is not None and \
                        set(b.outputs) & set(a.inputs):
                    blocked.add(name)
        absent = [n for n in late if n not in blocked] or late
        for name in absent:
            del self.roster[name]
            self.absent[name] = self.ledger.heard.get(name, 0)
        return absent

    def consumed(self, t_ns):
        """Tick t_ns is done: forget the windows before it."""
        self.ledger.prune(t_ns)
