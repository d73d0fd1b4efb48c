"""ROS plumbing shared by every node of the emulator (plant, controllers, tools).

- `declare_checked`: a ROS parameter with a range; a bad value ends the process with one line.
- `Diagnostics`: rate-limited reporting on /diagnostics with counters per condition.
- `run_node`: spin a node, turning ParameterError and Ctrl-C into a clean one-line exit.
- `sim_time_param`: nodes run on /clock by default (DESIGN.md section 3, "Time").
"""
import math
import re
import sys

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rclpy.exceptions import InvalidParameterTypeException
from rclpy.parameter import Parameter
from rclpy.qos import QoSProfile, ReliabilityPolicy, HistoryPolicy, DurabilityPolicy

from ..models.base import ParameterError

# Commands and sensors: reliable with a deep history, so that a lockstep plant that outruns a
# loaded recorder or controller for a moment loses no sample (keep-last 10 did, under load).
RELIABLE = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                      history=HistoryPolicy.KEEP_LAST, durability=DurabilityPolicy.VOLATILE)
CLOCK_QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                       history=HistoryPolicy.KEEP_LAST)


def declare_checked(node, name, default, low=None, high=None, choices=None, low_open=False):
    """Declare a parameter (or take the already-declared override) and validate it; raises
    ParameterError naming it and its allowed range."""
    if node.has_parameter(name):
        value = node.get_parameter(name).value
        if isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
    else:
        try:
            value = node.declare_parameter(name, default).value
        except InvalidParameterTypeException as e:   # e.g. a string given for a number
            given = re.search(r" to '(.*)' of type", str(e))
            raise ParameterError(name, given.group(1) if given else None,
                                 f'a {type(default).__name__} like {default!r}') from None
    if choices is not None:
        if value not in choices:
            raise ParameterError(name, value, 'one of ' + ', '.join(map(str, choices)))
        return value
    if isinstance(default, (int, float)) and not isinstance(default, bool):
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise ParameterError(name, value, _range(low, high, low_open))
        if (low is not None and (value < low or (low_open and value == low))) or \
                (high is not None and value > high):
            raise ParameterError(name, value, _range(low, high, low_open))
    return value


def _range(low, high, low_open):
    if low is not None and high is not None:
        return f"({low}, {high}]" if low_open else f"[{low}, {high}]"
    if low is not None:
        return f"> {low}" if low_open else f">= {low}"
    if high is not None:
        return f"<= {high}"
    return 'a finite number'


def fill_message(msg, fields, path=''):
    """Set nested message fields from a dict (as written in scenario files); returns msg.
    Unknown field names raise ParameterError naming the full path."""
    for key, value in fields.items():
        if not hasattr(msg, key):
            raise ParameterError(path + key, value, 'a field of ' + type(msg).__name__)
        if isinstance(value, dict):
            fill_message(getattr(msg, key), value, f'{path}{key}.')
        else:
            current = getattr(msg, key)
            if isinstance(current, float):
                value = float(value)
            setattr(msg, key, value)
    return msg


def message_type(name):
    """'geometry_msgs/msg/PoseStamped' (or 'geometry_msgs/PoseStamped') -> the class."""
    import importlib
    parts = name.split('/')
    if len(parts) == 2:
        parts = [parts[0], 'msg', parts[1]]
    if len(parts) != 3:
        raise ParameterError('type', name, 'pkg/msg/Type')
    try:
        return getattr(importlib.import_module(f'{parts[0]}.{parts[1]}'), parts[2])
    except (ImportError, AttributeError):
        raise ParameterError('type', name, 'an installed message type')


def use_sim_time_override():
    return [Parameter('use_sim_time', Parameter.Type.BOOL, True)]


class Diagnostics:
    """Counts conditions (rejected commands, dropouts, timeouts...) and publishes them on
    /diagnostics at most every `period` seconds of sim time, and at once for a new condition."""

    def __init__(self, node, hardware_id, period=1.0):
        self.node = node
        self.hardware_id = hardware_id
        self.period = period
        self.pub = node.create_publisher(DiagnosticArray, '/diagnostics', RELIABLE)
        self.counts = {}
        self.last_message = {}
        self.levels = {}
        self.last_publish = -math.inf

    def report(self, name, message, level=DiagnosticStatus.WARN, stamp=None):
        """Count and publish a condition; `level` is a DiagnosticStatus constant (bytes) or the
        plain integer 0..3 that ROS-free models return."""
        level = _level_bytes(level)
        new = name not in self.counts
        self.counts[name] = self.counts.get(name, 0) + 1
        self.last_message[name] = message
        self.levels[name] = level
        if new or self.counts[name] <= 3:
            # rclpy ties a severity to each call site: one call per level
            if level[0] >= DiagnosticStatus.ERROR[0]:
                self.node.get_logger().error(f'{name}: {message}')
            elif level == DiagnosticStatus.WARN:
                self.node.get_logger().warning(f'{name}: {message}')
            else:
                self.node.get_logger().info(f'{name}: {message}')
        if new:
            self.publish(stamp)

    def clear(self, name):
        """Mark a condition as gone (level OK) while keeping its count."""
        if name in self.levels and self.levels[name] != DiagnosticStatus.OK:
            self.levels[name] = DiagnosticStatus.OK
            self.last_message[name] = 'ok'

    def maybe_publish(self, t, stamp=None):
        if t - self.last_publish >= self.period:
            self.last_publish = t
            self.publish(stamp)

    def publish(self, stamp=None):
        msg = DiagnosticArray()
        msg.header.stamp = stamp if stamp is not None else self.node.get_clock().now().to_msg()
        ns = self.node.get_namespace().rstrip('/')
        for name, count in sorted(self.counts.items()):
            st = DiagnosticStatus()
            st.level = self.levels[name]
            st.name = f'{ns}/{self.node.get_name()}: {name}'
            st.hardware_id = self.hardware_id
            st.message = self.last_message[name]
            st.values = [KeyValue(key='count', value=str(count))]
            msg.status.append(st)
        if not msg.status:
            st = DiagnosticStatus(level=DiagnosticStatus.OK, name=f'{ns}/{self.node.get_name()}',
                                  hardware_id=self.hardware_id, message='ok')
            msg.status.append(st)
        self.pub.publish(msg)


def _level_bytes(level):
    return bytes([level]) if isinstance(level, int) else level

# [s] wall: a lockstep wait at start-up that lasts this long repeats its /clock (the plant's and
# the player's): the node under test may have matched the /clock publisher after the tick left.
NUDGE_AFTER = 1.0


def stopped_by_signal():
    """True once rclpy's SIGINT/SIGTERM handler has shut the context down. It does so from its
    own thread, so a publish or wait already under way fails ('context is invalid'): that is the
    stop the user asked for, not an error, and the node still exits 0."""
    return not rclpy.ok()


def run_node(factory, args=None, spin=None):
    """Create a node with `factory()` and spin it. A ParameterError ends the process with one
    line on stderr naming the parameter and exit code 2; SIGINT/SIGTERM end it cleanly."""
    rclpy.init(args=args)
    node = None
    code = 0
    try:
        node = factory()
        if spin is not None:
            spin(node)
        else:
            rclpy.spin(node)
    except ParameterError as e:
        print(f'{sys.argv[0].rsplit("/", 1)[-1]}: {e}', file=sys.stderr)
        code = 2
    except (KeyboardInterrupt, rclpy.executors.ExternalShutdownException):
        pass
    except Exception:
        if not stopped_by_signal():
            raise
    finally:
        if node is not None:
            close = getattr(node, 'close', None)
            if close is not None:
                close()
            node.destroy_node()
        if rclpy.ok():
            rclpy.try_shutdown()
    sys.exit(code)
