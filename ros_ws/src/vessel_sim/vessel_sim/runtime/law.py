"""The one interface of every computing participant of a lockstep world (controllers, the
manoeuvre driver): a `Law` declares its inputs and outputs (topic and message type) and has one
tick method, the messages of the tick in, the commands out. No rclpy: the same class runs in a
ROS node (vessel_sim/nodes/participant.py, one thin shell for all) and in the library loop.

    class Echo(Law):
        node_name = 'echo'
        def __init__(self, params, context):
            super().__init__(params, context)
            self.subscribe('in', Imu, self.on_imu)
            self.publish('out', Imu)
        def on_imu(self, msg): self.last = msg
        def compute(self, t_ns): return [('out', self.last)]

Inputs are handed over at each tick sorted by (stamp, the order `subscribe` was called, arrival);
a `schedule` input (setpoints) is handed over as soon as it is held, whatever its stamp, and the
law applies it at its stamp (`SetpointSchedule`). Outputs are stamped with the tick time.
"""
from dataclasses import dataclass

from builtin_interfaces.msg import Time

from ..models.base import ParameterError

from .diagnostics import WARN, Diagnostics


@dataclass(frozen=True)
class Port:
    topic: str            # relative to the participant's namespace (or absolute)
    type: type            # the message class
    schedule: bool = False


@dataclass
class LawContext:
    """Where a law runs: its fully qualified node name, and how it logs and publishes its
    diagnostics (given by the shell)."""
    name: str
    log: object                     # log(level 0 info | 1 warning | 2 error, text)
    publish_diagnostics: object     # publish(DiagnosticArray)


def stamp(t_ns):
    return Time(sec=int(t_ns // 1_000_000_000), nanosec=int(t_ns % 1_000_000_000))


def stamp_ns(time_msg):
    return time_msg.sec * 1_000_000_000 + time_msg.nanosec


class Law:
    node_name = ''          # the executable's node name
    default_rate = 10.0     # [Hz] of its ticks

    def __init__(self, params, context):
        self.params = params
        self.context = context
        self.rate = params.number('rate', self.default_rate, low=0.0, high=1000.0, low_open=True)
        self.period_ns = int(round(1e9 / self.rate))
        # the vessel's frames are '<name>/base_link' in a world of several (description/tree.py)
        self.frame_prefix = params.text('frame_prefix', '')
        if self.frame_prefix and not self.frame_prefix.endswith('/'):
            raise ParameterError('frame_prefix', self.frame_prefix,
                                 "'' or a name ending in /, e.g. rov2/")
        self.diag = Diagnostics(context.name, self.node_name, context.publish_diagnostics,
                                context.log)
        self.inputs, self.outputs, self._handlers = [], [], {}
        self.t_ns = 0

    # -- declaration -----------------------------------------------------------------------------
    def subscribe(self, topic, msg_type, handler, schedule=False):
        self.inputs.append(Port(topic, msg_type, schedule))
        self._handlers[topic] = handler

    def publish(self, topic, msg_type):
        self.outputs.append(Port(topic, msg_type))

    def schedule(self, topic, msg_type, validate=None):
        """A setpoint input applied at its stamps; returns its SetpointSchedule."""
        sched = SetpointSchedule(self, topic, validate)
        self.subscribe(topic, msg_type, sched.add, schedule=True)
        return sched

    # -- running ---------------------------------------------------------------------------------
    def tick(self, t_ns, messages):
        """Hand the tick's messages [(topic, msg)] to their handlers, then compute; returns the
        outputs [(topic, msg)] stamped t_ns."""
        self.t_ns = t_ns
        for topic, msg in messages:
            self._handlers[topic](msg)
        return self.compute(t_ns)

    def compute(self, t_ns):
        raise NotImplementedError

    def frame(self, name):
        """The vessel's frame `name` ('base_link') as its plant names it."""
        return self.frame_prefix + name

    def report(self, condition, message, level=WARN):
        self.diag.report(condition, message, level, self.t_ns)

    def log(self, text):
        self.context.log(0, text)


class SetpointSchedule:
    """Setpoints ordered by header stamp; `current(t_ns)` is the newest one due at t_ns. A message
    that fails `validate(msg)` (returns an error text) is reported and dropped."""

    def __init__(self, law, topic, validate=None):
        self.law, self.topic, self.validate = law, topic, validate
        self.items = []          # (stamp_ns, arrival index, msg), kept sorted
        self._arrivals = 0

    def add(self, msg):
        error = self.validate(msg) if self.validate else None
        if error:
            self.law.report(f'rejected {self.topic}', error)
            return
        self._arrivals += 1
        self.items.append((stamp_ns(msg.header.stamp), self._arrivals, msg))
        self.items.sort(key=lambda item: item[:2])

    def current(self, t_ns):
        due = None
        for t, _, msg in self.items:
            if t > t_ns:
                break
            due = msg
        return due
