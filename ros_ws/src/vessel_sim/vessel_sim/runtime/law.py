"""The one interface of every computing participant of a lockstep world (controllers, the
manoeuvre driver, the command replayer): a `Law` declares its inputs and outputs (topic and
message type) and has one tick method, the messages of the tick in, the commands out. No rclpy:
the same class runs in a ROS node (vessel_sim/nodes/participant.py, one thin shell for all) and
in the library loop (runtime/engine.py LawRunner).

    class Echo(Law):
        node_name = 'echo'
        def __init__(self, params, context):
            super().__init__(params, context)
            self.subscribe('in', Range, self.on_range)
            self.publish('out', Range)
        def on_range(self, msg):
            if not math.isfinite(msg.range):
                return self.reject('range invalid', f'range {msg.range}')
            self.last = msg
        def compute(self, t_ns): return [('out', self.last)]

The conventions every law follows, kept here rather than in each law:
- Inputs are handed over at each tick sorted by (stamp, the order `subscribe` was called,
  arrival); a `schedule` input (setpoints) is handed over as soon as it is held, whatever its
  stamp, and the law applies it at its stamp (`SetpointSchedule`).
- A handler returns REJECTED (`reject` reports why) for a message it does not use; the law keeps
  its last valid value. Until every input that is not a schedule has had a message accepted, the
  law is not computed and publishes nothing.
- An IMU's orientation is read by `subscribe_imu`: an invalid one is reported and the last valid
  one held (runtime/orientation.py).
- `vessel_config` binds the law to its vessel (parameters `vessel`, `params_file`).
- Outputs are message objects; each one left unstamped (header stamp zero) is stamped with the
  tick time, one that carries a stamp (a replayed command) keeps it. The control maths a law calls
  is `update(t, ...)` with t the tick time [s] (vessel_control/laws/).
"""
from dataclasses import dataclass

import yaml
from builtin_interfaces.msg import Time
from sensor_msgs.msg import Imu

from .. import registry
from ..config import load_vessel_config
from ..parameters import ParameterError

from .diagnostics import WARN, Diagnostics
from .orientation import Orientation


class _Rejected:
    def __repr__(self):
        return 'REJECTED'


REJECTED = _Rejected()      # what an input handler returns for a message it does not use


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
        # the vessel it runs for: scripts/run and the library loop name it for every law
        # (scenario.node_parameters); a law that reads the vessel's file calls vessel_config
        self.vessel = params.choice('vessel', ('',) + registry.names(), '')
        self.diag = Diagnostics(context.name, self.node_name, context.publish_diagnostics,
                                context.log)
        self.inputs, self.outputs, self._handlers = [], [], {}
        self._unheard = set()       # inputs (not schedules) that have had no message accepted
        self.t_ns = 0

    # -- declaration -----------------------------------------------------------------------------
    def vessel_config(self, default):
        """The loaded parameter file (config.load_vessel_config) of the vessel this law controls:
        parameter `vessel`, a registered vessel (default `default`), and `params_file` (default
        the vessel's own), as the plant reads them. The vessel's name is then `self.vessel`."""
        self.vessel = self.vessel or default
        params_file = self.params.text('params_file', '')
        try:
            config = load_vessel_config(self.vessel, params_file or None)
        except ParameterError:
            raise
        except (ValueError, OSError, yaml.YAMLError) as e:
            raise ParameterError('params_file', params_file or self.vessel,
                                 f'a readable file ({" ".join(str(e).split())})') from None
        return _Needed(config, '', self)

    def subscribe(self, topic, msg_type, handler, schedule=False):
        """`handler(msg)` at each message of `topic`; it returns REJECTED for one it does not
        use. A `schedule` input (setpoints) does not hold the law back before its first."""
        self.inputs.append(Port(topic, msg_type, schedule))
        self._handlers[topic] = handler
        if not schedule:
            self._unheard.add(topic)

    def subscribe_imu(self, topic, handler):
        """An IMU input (sensor_msgs/Imu) whose orientation is read first: returns its
        Orientation (`euler` the last valid one, `fresh`); `handler(msg)` is called once a valid
        orientation is held (before, the message is rejected)."""
        orientation = Orientation(self, topic)

        def on_imu(msg):
            return REJECTED if orientation.read(msg) is None else handler(msg)
        self.subscribe(topic, Imu, on_imu)
        return orientation

    def publish(self, topic, msg_type):
        self.outputs.append(Port(topic, msg_type))

    def schedule(self, topic, msg_type, validate=None):
        """A setpoint input applied at its stamps; returns its SetpointSchedule."""
        sched = SetpointSchedule(self, topic, validate)
        self.subscribe(topic, msg_type, sched.add, schedule=True)
        return sched

    # -- running ---------------------------------------------------------------------------------
    def tick(self, t_ns, messages):
        """Hand the tick's messages [(topic, msg)] to their handlers, then compute once every
        input has been heard; returns the outputs [(topic, msg)], those left unstamped stamped
        t_ns."""
        self.t_ns = t_ns
        for topic, msg in messages:
            if self._handlers[topic](msg) is not REJECTED:
                self._unheard.discard(topic)
        if self._unheard:
            return []
        outputs = self.compute(t_ns)
        for _, msg in outputs:
            header = getattr(msg, 'header', None)
            if header is not None and header.stamp.sec == 0 and header.stamp.nanosec == 0:
                header.stamp = stamp(t_ns)
        return outputs

    def compute(self, t_ns):
        """The outputs [(topic, message)] of tick t_ns."""
        raise NotImplementedError

    def frame(self, name):
        """The vessel's frame `name` ('base_link') as its plant names it."""
        return self.frame_prefix + name

    def report(self, condition, message, level=WARN):
        self.diag.report(condition, message, level, self.t_ns)

    def reject(self, condition, message, level=WARN):
        """Report why an input message is not used; returns REJECTED (a handler's answer)."""
        self.report(condition, message, level)
        return REJECTED

    def log(self, text):
        self.context.log(0, text)


class _Needed(dict):
    """A vessel's parameter file (and its sections) as a law reads it: a key the file lacks
    (the heading autopilot run for the ROV) is an error naming the `vessel` parameter, not a
    KeyError from inside the law."""

    def __init__(self, values, path, law):
        super().__init__({k: _Needed(v, f'{path}{k}.', law) if isinstance(v, dict) else v
                          for k, v in values.items()})
        self.path, self.law = path, law

    def __missing__(self, key):
        raise ParameterError('vessel', self.law.vessel, f'a vessel whose parameter file has '
                             f'{self.path}{key}, which {self.law.node_name} reads')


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
