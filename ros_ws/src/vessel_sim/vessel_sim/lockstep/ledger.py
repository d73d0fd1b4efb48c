"""What one participant knows of the others: their latest announcement and the windows they
announced, so that it can tell how many messages of each topic to expect in a window.

A participant's announcements reach each reader in the order they were sent (one reliable
writer: DDS keeps its order), so once its tick t is heard, every window before t is known."""
import bisect


class Ledger:
    def __init__(self, own_name):
        self.own = own_name
        self.latest = {}        # name -> latest Announcement (latest instance of that name)
        self.heard = {}         # name -> number of announcements received from it
        self._stamps = {}       # (name, instance) -> [stamp_ns] of its ticks, ascending
        self._windows = {}      # (name, instance) -> [Announcement], same order
        self._sums = {}         # (name, instance) -> (latest stamp summed, {topic: messages})

    def update(self, a):
        """Take an announcement; True when it tells something new about who is there (a new
        participant or instance, other inputs/outputs or readiness)."""
        if a.source == self.own:
            return False
        self.heard[a.source] = self.heard.get(a.source, 0) + 1
        prev = self.latest.get(a.source)
        new = prev is None or prev.instance != a.instance or prev.inputs != a.inputs or \
            prev.outputs != a.outputs or prev.ready != a.ready or prev.peers != a.peers
        if prev is None or prev.instance != a.instance or a.stamp_ns >= prev.stamp_ns:
            self.latest[a.source] = a
        key = (a.source, a.instance)
        stamps = self._stamps.setdefault(key, [])
        windows = self._windows.setdefault(key, [])
        i = bisect.bisect_left(stamps, a.stamp_ns)
        if a.stamp_ns >= 0 and (i == len(stamps) or stamps[i] != a.stamp_ns):
            stamps.insert(i, a.stamp_ns)
            windows.insert(i, a)
        last, sums = self._sums.get(key, (-1, {}))
        if a.period_ns > 0 and a.stamp_ns > last:     # windows come in order, each once
            for topic, n in zip(a.outputs, a.counts):
                sums[topic] = sums.get(topic, 0) + n
            self._sums[key] = (a.stamp_ns, sums)
        return new

    def reached(self, name, instance, t_ns):
        """True when that participant has announced a tick at or after t_ns."""
        stamps = self._stamps.get((name, instance))
        return bool(stamps) and stamps[-1] >= t_ns

    def producers(self, topic, among=None):
        """Names of the known participants that publish `topic` (restricted to `among`)."""
        return [n for n, a in self.latest.items()
                if topic in a.outputs and (among is None or n in among)]

    def readers(self, topic):
        return [n for n, a in self.latest.items() if topic in a.inputs]

    def _current(self, producers):
        """(key, latest announcement) of the producers {name: instance} still in that instance."""
        for name, instance in producers.items():
            a = self.latest.get(name)
            if a is not None and a.instance == instance:
                yield (name, instance), a

    def expected(self, topic, lo_ns, hi_ns, producers):
        """Messages on `topic` the producers {name: instance} announced in (lo_ns, hi_ns]; a
        producer that never ticks counts in total."""
        total = 0
        for key, a in self._current(producers):
            if a.period_ns == 0:
                total += a.count(topic)
                continue
            stamps = self._stamps.get(key, [])
            windows = self._windows.get(key, [])
            for i in range(bisect.bisect_right(stamps, lo_ns), bisect.bisect_right(stamps, hi_ns)):
                total += windows[i].count(topic)
        return total

    def total(self, topic, producers):
        """Messages on `topic` the producers {name: instance} announced over the whole run."""
        total = 0
        for key, a in self._current(producers):
            if a.period_ns == 0:
                total += a.count(topic)
            else:
                total += self._sums.get(key, (-1, {}))[1].get(topic, 0)
        return total

    def prune(self, before_ns):
        """Forget the windows that end before `before_ns` (they have been consumed)."""
        for key, stamps in self._stamps.items():
            cut = bisect.bisect_left(stamps, before_ns)
            if cut > 1:
                del stamps[:cut - 1]
                del self._windows[key][:cut - 1]
