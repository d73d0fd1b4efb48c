"""The world's tick engine, the one stepping loop of the graph's plant (nodes/plant.py) and of the
library loop (runtime/library.py). No ROS.

At each grid point t of the world (runtime/world.py): every vessel due publishes its samples
and, at the state rate, its state; on the last one, its diagnostics; `pace(t)` (realtime: wait
for the wall clock and let the held outputs go); `/clock`; then `sync(t, final)`, what happens
between the plants' outputs and their commands: in the graph, the lockstep barrier waits for the
participants ticking at t (docs/lockstep.md); in process, the laws ticking at t compute
(`Laws.tick`). Then the vessels apply the commands due and integrate to the next grid point.

`Laws` holds a world's laws in one process: each with the window rule of its ROS shell
(lockstep/window.py), ticking at the multiples of its period, producers before their readers.
"""
from ..lockstep.window import Window
from ..scenario import topic_name
from .messages import Encoded


class Engine:
    def __init__(self, world, duration, publish_clock, sync, pace=None, running=None):
        """`duration` [s] (0: until `running()` is false); `publish_clock(t_ns)`;
        `sync(t_ns, final)`; `pace(t_ns)` or None (lockstep); `running()` or None (always)."""
        self.world = world
        self.end = world.end_ns(duration)
        self.publish_clock, self.sync, self.pace = publish_clock, sync, pace
        self.running = running or (lambda: True)

    def run(self, progress=None):
        """Step to the end; `progress(t_ns)` at every whole simulated second."""
        world = self.world
        while self.running():
            t = world.t_ns
            final = self.end is not None and t >= self.end
            world.publish()
            if final:
                for v in world.vessels:
                    v.diag.publish(t)
            if self.pace is not None:
                self.pace(t)
            self.publish_clock(t)
            self.sync(t, final)
            if progress is not None and t % 1_000_000_000 == 0:
                progress(t)
            if final:
                break
            world.advance()


class LawRunner:
    """One law in process: its inputs held in its window, its outputs published at its ticks."""

    def __init__(self, law, fq_name, ns, publish):
        """`publish(topic, Encoded)`: where its outputs go (fully qualified topics)."""
        self.law, self.name, self.publish = law, fq_name, publish
        self.inputs = [topic_name(ns, p.topic) for p in law.inputs]
        self.outputs = [(topic_name(ns, p.topic), p) for p in law.outputs]
        self._output_topic = {p.topic: fq for fq, p in self.outputs}
        self._port_topic = {topic_name(ns, p.topic): p.topic for p in law.inputs}
        self.window = Window(self.inputs, [t for t, p in zip(self.inputs, law.inputs)
                                           if p.schedule])

    def inbox(self, topic, stamp_ns, msg):
        self.window.add(topic, stamp_ns, msg)

    def tick(self, t_ns):
        messages = [(self._port_topic[topic], msg) for topic, msg in self.window.take(t_ns)]
        for topic, msg in self.law.tick(t_ns, messages):
            self.publish(self._output_topic[topic], Encoded.of(msg))
        self.law.diag.maybe_publish(t_ns)


class Laws:
    """A world's laws in one process, each computing at the multiples of its period in the
    order their inputs require (a producer before its readers: station keeping, then the
    allocator that reads its wrench)."""

    def __init__(self, runners):
        self.runners = _ordered(runners)

    def tick(self, t_ns, final=False):
        for runner in self.runners:
            if t_ns % runner.law.period_ns == 0:
                runner.tick(t_ns)


def _ordered(runners):
    out, left = [], list(runners)
    while left:
        ready = [r for r in left if not any(
            set(r.inputs) & {t for t, _ in o.outputs} for o in left if o is not r)]
        if not ready:                   # a cycle: the graph would stall on it as well
            raise ValueError('laws reading each other\'s outputs at one tick: '
                             + ', '.join(r.name for r in left))
        out += ready
        left = [r for r in left if r not in ready]
    return out
