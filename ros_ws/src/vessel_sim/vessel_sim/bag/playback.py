"""Playback timing and topic selection of the player (no ROS).

Bag time t_b maps to wall time w = w0 + (t_b - t0) / rate; pausing freezes t_b, resuming shifts
w0 so playback continues where it stopped. Generated /clock ticks (when the bag has no /clock of
its own) fall on exact multiples of the clock period, so controllers that step on ticks at
their own rate (vessel_control ControllerNode) see the same ticks as in the recorded run.
"""
import heapq
import itertools
import re


class PlaybackClock:
    def __init__(self, rate, t0_ns, wall0, paused=False):
        if not rate > 0.0:
            raise ValueError('rate must be > 0')
        self.rate = float(rate)
        self.t0_ns = int(t0_ns)
        self.wall0 = float(wall0)
        self.paused_at = self.t0_ns if paused else None

    @property
    def paused(self):
        return self.paused_at is not None

    def bag_now(self, wall):
        if self.paused_at is not None:
            return self.paused_at
        return self.t0_ns + int(round((wall - self.wall0) * self.rate * 1e9))

    def wall_due(self, t_ns):
        """Wall time at which bag time t_ns is due; None while paused."""
        if self.paused_at is not None:
            return None
        return self.wall0 + (t_ns - self.t0_ns) / (self.rate * 1e9)

    def pause(self, wall):
        if self.paused_at is None:
            self.paused_at = self.bag_now(wall)

    def resume(self, wall):
        if self.paused_at is not None:
            self.t0_ns, self.wall0, self.paused_at = self.paused_at, float(wall), None

    def restart(self, t0_ns, wall):
        """Start again from t0_ns (loop), keeping the pause state."""
        if self.paused_at is not None:
            self.paused_at = int(t0_ns)
        else:
            self.t0_ns, self.wall0 = int(t0_ns), float(wall)


def clock_ticks(start_ns, stop_ns, period_ns):
    """Multiples of period_ns in [start_ns, stop_ns]."""
    k = -(-start_ns // period_ns)
    while k * period_ns <= stop_ns:
        yield k * period_ns
        k += 1


def schedule(messages, start_ns, stop_ns, clock_period_ns=0):
    """Merge (t, topic, data) messages within [start_ns, stop_ns] with generated clock ticks;
    yields (t, topic, data) with topic None for a generated clock tick. A tick, generated or
    recorded, comes after the other messages of the same time, as the plant publishes /clock
    after the samples of a step: a controller stepping on the tick has those samples already.
    (The recorder's arrival order within one time is the executor's, not the publisher's.)"""
    def window():
        for m in messages:
            if m[0] < start_ns:
                continue
            if m[0] > stop_ns:
                return
            yield m
    # a recorded /clock goes after the other messages of its time, as the plant sends it
    streams = [((t, 1 if topic == '/clock' else 0, topic, data) for t, topic, data in window())]
    if clock_period_ns:
        streams.append(((t, 1, None, None)
                        for t in clock_ticks(start_ns, stop_ns, clock_period_ns)))
    for _, group in itertools.groupby(heapq.merge(*streams, key=lambda m: m[0]),
                                      key=lambda m: m[0]):
        for t, _, topic, data in sorted(group, key=lambda m: m[1]):
            yield t, topic, data


def select_topics(names, topics=None, regex=None, exclude=None):
    """The bag topic names to play: all, or those listed / matching, minus excluded."""
    pattern = re.compile(regex) if regex else None
    skip = re.compile(exclude) if exclude else None
    out = []
    for name in names:
        if topics or pattern:
            if not ((topics and name in topics) or (pattern and pattern.search(name))):
                continue
        if skip and skip.search(name):
            continue
        out.append(name)
    return out


def parse_remaps(rules):
    """['/a:=/b', ...] -> {'/a': '/b'}."""
    out = {}
    for rule in rules or []:
        old, sep, new = rule.partition(':=')
        if not sep or not old or not new:
            raise ValueError(f"remap rule {rule!r} is not 'FROM:=TO'")
        out[old] = new
    return out
