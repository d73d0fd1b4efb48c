"""Which held input messages a participant's tick hands over, and in which order: the one rule
of the lockstep graph (lockstep/follower.py) and of the library loop (runtime/engine.py), see
docs/lockstep.md#when-a-participant-computes.

At tick t with window (lo, t], a message is due when it is stamped at or before t, or when its
input is a schedule (setpoints: handed over as soon as held, applied by the law at its stamp).
Due messages are handed over sorted by (stamp, input order, arrival), never in arrival order.
"""


class Window:
    def __init__(self, inputs, schedule_inputs=()):
        """`inputs`: topics in subscription order; `schedule_inputs`: those handed over at once."""
        self._index = {t: i for i, t in enumerate(inputs)}
        self.schedule = set(schedule_inputs)
        self._held = []             # (stamp, input index, arrival, topic, item), unsorted
        self._arrivals = 0

    def add(self, topic, stamp_ns, item):
        self._arrivals += 1
        self._held.append((stamp_ns, self._index[topic], self._arrivals, topic, item))

    def take(self, t_ns, lo_ns=None):
        """[(topic, item)] due at tick t_ns, in hand-over order; they are no longer held. With
        `lo_ns` (a participant's first tick after admission), samples stamped at or before it
        are dropped: they were published before the participant took part."""
        due, keep = [], []
        for m in self._held:
            scheduled = m[3] in self.schedule
            if scheduled or m[0] <= t_ns:
                if scheduled or lo_ns is None or m[0] > lo_ns:
                    due.append(m)
            else:
                keep.append(m)
        self._held = keep
        due.sort(key=lambda m: m[:3])
        return [(m[3], m[4]) for m in due]
