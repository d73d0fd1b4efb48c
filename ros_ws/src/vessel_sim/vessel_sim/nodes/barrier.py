"""The coordinating side of the lockstep barrier in a ROS process, one loop for the plant and the
player (docs/lockstep.md): start-up until the expected participants can be admitted, the wait
at a tick until every participant ticking there has answered and what it announced is held,
the lockstep timeout, and the compatibility mode's waits for outside topics.
"""
import time

import rclpy

from .common import NUDGE_AFTER


class Outside:
    """Topics of outside nodes that do not speak the barrier (the compatibility mode,
    docs/lockstep.md#compatibility-mode): at a compatibility tick t each is waited for until
    it has a message stamped at or after t. One that times out is not waited for again until
    it is heard again."""

    def __init__(self, newest, waived=None, first_wait=None):
        """`newest`: {topic: () -> newest stamp heard (-1: none)}; `waived(key)`: a participant
        publishes it, no need to wait; `first_wait(key, t_ns)`: called once per key, the first
        time it is waited for."""
        self.newest = newest
        self.waived = waived or (lambda key: False)
        self.first_wait = first_wait or (lambda key, t_ns: None)
        self.absent = {}            # key -> the tick it timed out at
        self.answered = set()       # keys answered once: no more nudges for them
        self._waited = set()

    def pending(self, t_ns):
        out = []
        for key, newest in self.newest.items():
            stamp = newest()
            if key in self.absent:
                if stamp <= self.absent[key]:
                    continue            # not heard again since it timed out
                del self.absent[key]
            if stamp >= t_ns or self.waived(key):
                continue
            if key not in self._waited:
                self._waited.add(key)
                self.first_wait(key, t_ns)
            out.append(key)
        return out

    def unanswered(self, keys):
        return any(k not in self.answered for k in keys)


class Barrier:
    def __init__(self, links, timeout, report, nudge=None):
        """`links`: the CoordinatorLinks of the process; `timeout` [s] wall time a tick waits;
        `report(where, text, t_ns)`: how a timeout is told, `where` the link or the outside
        topic concerned (the plant: on that vessel's /diagnostics; the player: its log);
        `nudge(t_ns)`: publish /clock t again (an outside node may have missed the first while
        its subscription matched)."""
        self.links, self.timeout, self.report = links, timeout, report
        self.nudge = nudge

    def start(self, executor, timeout, warn):
        """Until every link has started (its expected participants admitted); after `timeout`
        [s] starts without the missing ones, named by `warn(text)`."""
        deadline = time.monotonic() + timeout
        while rclpy.ok():
            ready = [link.evaluate() for link in self.links]
            for link, ok in zip(self.links, ready):
                if not link.coordinator.started:
                    link.coordinator.start(ok)
            if all(link.coordinator.started for link in self.links):
                return
            if time.monotonic() > deadline:
                missing = sorted(n for link in self.links for n in link.coordinator.expected
                                 if n not in link.coordinator.roster)
                warn(f'starting after {timeout:g} s without {", ".join(missing)}')
                for link in self.links:
                    link.coordinator.expected = set()
                    link.coordinator.start(True)
                return
            executor.spin_once(timeout_sec=0.05)

    def wait(self, executor, t_ns, ticking, outside=None):
        """Until every participant of the `ticking` links has announced tick t_ns and the
        messages announced for its inputs are held, and every `outside` topic has answered t_ns
        (None: none waited for)."""
        deadline = time.monotonic() + self.timeout
        nudge = time.monotonic() + NUDGE_AFTER
        while rclpy.ok():
            late, short = [], []
            for link in ticking:
                names, topics = link.waiting(t_ns)
                late += [(link, n) for n in names]
                short += [(link, x) for x in topics]
            pending = outside.pending(t_ns) if outside is not None else []
            if not (late or short or pending):
                if outside is not None:
                    outside.answered.update(outside.newest)
                break
            now = time.monotonic()
            if now >= deadline:
                if not self._timed_out(t_ns, late, short, pending, outside):
                    break
                deadline = now + self.timeout
                continue
            if pending and self.nudge and outside.unanswered(pending) and now >= nudge:
                self.nudge(t_ns)
                nudge = now + NUDGE_AFTER
            executor.spin_once(timeout_sec=min(0.5, deadline - now))
        for link in ticking:
            link.coordinator.consumed(t_ns)

    def _timed_out(self, t_ns, late, short, pending, outside):
        """Declare the silent absent (True: wait on for the others), or give up on messages
        that never came (False)."""
        when = f't = {t_ns * 1e-9:.3f} s within {self.timeout:g} s'
        for link in {link for link, _ in late}:
            for name in link.coordinator.timeout([n for k, n in late if k is link]):
                self.report(link, f'{name} did not answer {when}; going on without it until '
                                  'it is heard again', t_ns)
            link.announce()
        for key in pending:
            outside.absent[key] = t_ns
            self.report(key, f'no {key} for {when}; going on without waiting for it until it '
                              'is heard again', t_ns)
        if late or pending:
            return True
        for link, topic in short:
            self.report(link, f'messages announced on {topic} for {when} did not arrive; going '
                              'on without them', t_ns)
        return False
