"""A participant's side of the barrier: it buffers its input messages and says when a tick may be
computed and with which messages (docs/lockstep.md#when-a-participant-computes).

A tick t (a multiple of the participant's period, announced by the coordinator, at or after the
tick it was admitted at) is computed once, for every input topic, it holds at least as many
messages stamped in its window (previous tick, t] as the producers admitted in the roster have
announced for that window, and every such producer has announced its own latest tick at or
before t. A producer that never ticks (a setpoint publisher) counts in total. Which messages
are handed over, and in which order: lockstep/window.py.
"""
import bisect

from .ledger import Ledger
from .window import Window


class Follower:
    def __init__(self, name, instance, inputs, period_ns, schedule_inputs=()):
        """`inputs`: fully qualified topics in subscription order; `schedule_inputs`: those
        handed over as soon as they are held whatever their stamp (setpoints, which take effect
        at their stamps); `period_ns` > 0."""
        if period_ns <= 0:
            raise ValueError('a follower needs a period > 0')
        self.name, self.instance = name, instance
        self.inputs = list(inputs)
        self.period_ns = int(period_ns)
        self.ledger = Ledger(name)
        self._coord = {}            # stamp -> latest coordinator announcement for it
        self._entry = None          # our entry in the latest roster heard
        self._window = Window(self.inputs, schedule_inputs)
        self._stamps = {t: [] for t in self.inputs}   # received stamps per topic, sorted
        self._totals = dict.fromkeys(self.inputs, 0)
        self.last_tick = None

    # -- what arrives ----------------------------------------------------------------------------
    def on_announcement(self, a):
        """True when it changes what this participant knows of the others (re-announce then)."""
        changed = self.ledger.update(a)
        if a.coordinator:
            self._entry = _entry(a, self.name, self.instance)
            if a.stamp_ns >= 0 and (self.last_tick is None or a.stamp_ns > self.last_tick):
                self._coord[a.stamp_ns] = a
        return changed

    def on_message(self, topic, stamp_ns, item):
        self._window.add(topic, stamp_ns, item)
        bisect.insort(self._stamps[topic], stamp_ns)
        self._totals[topic] += 1

    # -- what the shell asks -------------------------------------------------------------------
    def peers(self):
        return sorted(self.ledger.latest)

    def required_matches(self, outputs):
        """{topic: matched endpoints needed}: the known producers of each input and the known
        readers of each output (the shell compares them with its own matched counts)."""
        need = {t: len(self.ledger.producers(t)) for t in self.inputs}
        for t in outputs:
            need[t] = len(self.ledger.readers(t))
        return need

    def since(self):
        """The tick this participant is admitted from (latest roster heard), or None."""
        return self._entry.since_ns if self._entry else None

    def next_tick(self):
        """(t_ns, window start, [(topic, item)], final) of the next tick that may be computed,
        or None (then wait for more announcements or messages); `final`: the coordinator's last
        tick. Ticks come one after the other, from the tick of admission on."""
        if self._entry is None:
            return None
        since = self._entry.since_ns
        if self.last_tick is None or since > self.last_tick:     # (re-)admitted
            t, lo = since, since - self.period_ns
        else:
            t, lo = self.last_tick + self.period_ns, self.last_tick
        a = self._coord.get(t)
        if a is None or _entry(a, self.name, self.instance) is None or \
                not self._complete(t, lo, a):
            return None
        return t, lo, self._take(t, lo), a.final

    # -- the rule ----------------------------------------------------------------------------------
    def _producers(self, topic, t, a):
        """{name: instance} of the admitted producers of `topic` at t, or None when one of them
        has not announced its latest tick at or before t yet."""
        out = {}
        for name in self.ledger.producers(topic):
            if name == a.source:
                instance, since = a.instance, 0
            else:
                entry = next((e for e in a.roster if e.name == name), None)
                if entry is None or entry.since_ns > t:
                    continue
                instance, since = entry.instance, entry.since_ns
            period = self.ledger.latest[name].period_ns
            if period > 0:
                last = t - t % period
                if last >= since and not self.ledger.reached(name, instance, last):
                    return None
            out[name] = instance
        return out

    def _complete(self, t, lo, a):
        for e in a.roster:             # who the producers are is known only once all are heard
            known = self.ledger.latest.get(e.name)
            if e.name != self.name and (known is None or known.instance != e.instance):
                return False
        for topic in self.inputs:
            producers = self._producers(topic, t, a)
            if producers is None:
                return False
            periodic = {n: i for n, i in producers.items() if self.ledger.latest[n].period_ns > 0}
            fixed = {n: i for n, i in producers.items() if n not in periodic}
            stamps = self._stamps[topic]
            held = bisect.bisect_right(stamps, t) - bisect.bisect_right(stamps, lo)
            if held < self.ledger.expected(topic, lo, t, periodic):
                return False
            if self._totals[topic] < self.ledger.expected(topic, lo, t, fixed):
                return False
        return True

    def _take(self, t, lo):
        due = self._window.take(t, lo if self.last_tick is None else None)
        self.last_tick = t
        for topic, stamps in self._stamps.items():
            del stamps[:bisect.bisect_right(stamps, lo)]
        for stamp in [s for s in self._coord if s <= t]:
            del self._coord[stamp]
        self.ledger.prune(lo)
        return due


def _entry(a, name, instance):
    return next((e for e in a.roster if e.name == name and e.instance == instance), None)
