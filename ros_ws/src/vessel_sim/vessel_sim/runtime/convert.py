"""Ground truth and sensor measurements -> standard ROS messages (ENU/FLU), serialized, in one
place; and messages filled from scenario files. No rclpy.

Frames: world `odom` (ENU, origin at the scenario's start point), body `base_link` (FLU), sensors
their own frame ids; the callers add the vessel's frame prefix in a world of several
(description/tree.py). Covariances come from the sensors' noise models; -1 in element 0 marks a
quantity the sensor does not provide (sensor_msgs/Imu convention). Every function takes the
time t_ns [ns] and returns the message as flat values (runtime/messages.py): encoded to CDR
where it is published or recorded, made into an object for a reader in the same process.
"""
import importlib
import math

import numpy as np
from builtin_interfaces.msg import Time
from geometry_msgs.msg import TwistWithCovarianceStamped, Vector3Stamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import FluidPressure, Imu, JointState, NavSatFix, NavSatStatus, Range
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage
from vessel_msgs.msg import ActuatorState, VesselState

from .. import frames
from ..parameters import ParameterError
from ..sensors import measurements as m
from .cdr import encoder
from .messages import Encoded

TWO_PI = 2.0 * math.pi
ZERO9 = (0.0,) * 9
ZERO36 = (0.0,) * 36
_IMU, _ODOM, _STATE, _PRESSURE = encoder(Imu), encoder(Odometry), encoder(VesselState), \
    encoder(FluidPressure)
_TWIST, _RANGE, _FIX, _WIND, _CLOCK = encoder(TwistWithCovarianceStamped), encoder(Range), \
    encoder(NavSatFix), encoder(Vector3Stamped), encoder(Clock)
_TF, _JOINTS, _STRING = encoder(TFMessage), encoder(JointState), encoder(String)
_ACTUATORS = encoder(ActuatorState)
_ACTUATOR_DEFAULTS = _ACTUATORS.values(ActuatorState())
# ActuatorState field (or (surfaces|flaps, field)) -> its index among the encoder's values
_ACTUATOR_INDEX = {path if len(path) > 1 else path[0]: i
                   for i, (_, _, path) in enumerate(_ACTUATORS.layout)}
_ACTUATOR_INTS = {k for k, kind in ActuatorState.get_fields_and_field_types().items()
                  if kind.startswith('uint')}


def time_msg(t_ns):
    return Time(sec=int(t_ns // 1_000_000_000), nanosec=int(t_ns % 1_000_000_000))


def _stamp(t_ns):
    return divmod(int(t_ns), 1_000_000_000)


def _diag(v):
    return (v[0], 0.0, 0.0, 0.0, v[1], 0.0, 0.0, 0.0, v[2])


def _floats(v):
    """A vector's elements as Python floats: the arithmetic below on numpy scalars costs
    several times as much, for the same IEEE results."""
    return v.tolist() if isinstance(v, np.ndarray) else v


def clock(t_ns):
    return Encoded(_CLOCK, _stamp(t_ns))


def odometry(t_ns, x, frame='odom', child='base_link'):
    """nav_msgs/Odometry: pose of base_link in odom (ENU), twist in base_link (FLU); ground truth:
    the covariances stay zero."""
    x = _floats(x)
    qx, qy, qz, qw = frames.enu_quaternion_from_marine(x[3], x[4], x[5])
    return Encoded(_ODOM, [*_stamp(t_ns), frame, child, x[1], x[0], -x[2], qx, qy, qz, qw, *ZERO36,
                         x[6], -x[7], -x[8], x[9], -x[10], -x[11], *ZERO36])


def vessel_state(t_ns, vessel, truth, water_velocity_body, x, frame='odom_ned'):
    """vessel_msgs/VesselState: ground truth in NED/FRD (frame odom_ned)."""
    v_ned = (frames.rotation_ned_from_body(x[3], x[4], x[5]) @ x[6:9]).tolist()
    x = _floats(x)
    vr = _floats(water_velocity_body)
    drift = math.atan2(vr[1], vr[0]) if abs(vr[0]) + abs(vr[1]) > 1e-9 else 0.0
    return Encoded(_STATE, [
        *_stamp(t_ns), frame, vessel, x[0], x[1], x[2], x[3], x[4], x[5] % TWO_PI,
        x[6], x[7], x[8], x[9], x[10], x[11], math.hypot(v_ned[0], v_ned[1]),
        math.sqrt(vr[0] * vr[0] + vr[1] * vr[1] + vr[2] * vr[2]),
        math.atan2(v_ned[1], v_ned[0]) % TWO_PI, drift, x[2]])


def imu(t_ns, frame_id, meas: m.ImuMeasurement):
    if meas.orientation_variance[0] < 0.0:     # no orientation estimate at this sample
        q, cov = (0.0, 0.0, 0.0, 1.0), (-1.0,) + ZERO9[1:]
    else:
        # roll/pitch variances map to rotations about x/y (FLU); heading about -z: same variance
        q, cov = frames.enu_quaternion_from_marine(*_floats(meas.orientation)), \
            _diag(meas.orientation_variance)
    w, a = _floats(meas.angular_velocity), _floats(meas.linear_acceleration)
    return Encoded(_IMU, [*_stamp(t_ns), frame_id, *q, *cov, w[0], -w[1], -w[2],
                        *_diag(meas.angular_velocity_variance), a[0], -a[1], -a[2],
                        *_diag(meas.linear_acceleration_variance)])


def pressure(t_ns, frame_id, meas: m.PressureMeasurement):
    return Encoded(_PRESSURE, [*_stamp(t_ns), frame_id, meas.pressure, meas.variance])


def dvl_twist(t_ns, frame_id, meas: m.VelocityMeasurement):
    v, var = meas.velocity, meas.variance
    cov = [0.0] * 36
    cov[0], cov[7], cov[14] = var[0], var[1], var[2]
    cov[21] = cov[28] = cov[35] = -1.0     # angular velocity not measured
    return Encoded(_TWIST, [*_stamp(t_ns), frame_id, v[0], -v[1], -v[2], 0.0, 0.0, 0.0, *cov])


def range_msg(t_ns, frame_id, meas: m.RangeMeasurement):
    return Encoded(_RANGE, [*_stamp(t_ns), frame_id, int(meas.radiation_type),
                          meas.field_of_view, meas.min_range, meas.max_range, meas.range,
                          meas.variance])


def navsatfix(t_ns, frame_id, meas: m.FixMeasurement):
    var = meas.variance_enu
    return Encoded(_FIX, [*_stamp(t_ns), frame_id, NavSatStatus.STATUS_FIX,
                        NavSatStatus.SERVICE_GPS, meas.latitude, meas.longitude, meas.altitude,
                        *_diag(var), NavSatFix.COVARIANCE_TYPE_DIAGONAL_KNOWN])


def wind(t_ns, frame_id, meas: m.WindMeasurement):
    """Apparent wind as the air velocity in the sensor frame (FLU), where the air goes."""
    v = meas.velocity_body
    return Encoded(_WIND, [*_stamp(t_ns), frame_id, v[0], -v[1], -v[2]])


def transforms(t_ns, items):
    """tf2_msgs/TFMessage of [(parent, child, (x, y, z), (qx, qy, qz, qw))], all stamped t_ns."""
    sec, nsec = _stamp(t_ns)
    return Encoded(_TF, [[[sec, nsec, parent, child, *xyz, *q] for parent, child, xyz, q in items]])


def joint_state(t_ns, positions):
    """sensor_msgs/JointState of [(joint name, position)]: positions only, no frame."""
    return Encoded(_JOINTS, [*_stamp(t_ns), '', [n for n, _ in positions],
                           [p for _, p in positions], [], []])


def text(value):
    """std_msgs/String."""
    return Encoded(_STRING, [value])


def actuator_state(t_ns, fields):
    """vessel_msgs/ActuatorState from a model's actuator_state() dict (the nested headers
    unstamped); the fields it leaves out keep their defaults."""
    values = list(_ACTUATOR_DEFAULTS)
    values[0], values[1] = _stamp(t_ns)
    index = _ACTUATOR_INDEX
    for key, value in fields.items():
        if key == 'surfaces' or key == 'flaps':
            for k, v in value.items():
                values[index[key, k]] = float(v)
        elif key in _ACTUATOR_INTS:
            values[index[key]] = int(value)
        else:
            values[index[key]] = value if isinstance(value, (list, tuple)) else float(value)
    return Encoded(_ACTUATORS, values)


# measurement type -> (ROS message type, converter)
CONVERTERS = {
    m.ImuMeasurement: (Imu, imu),
    m.PressureMeasurement: (FluidPressure, pressure),
    m.VelocityMeasurement: (TwistWithCovarianceStamped, dvl_twist),
    m.RangeMeasurement: (Range, range_msg),
    m.FixMeasurement: (NavSatFix, navsatfix),
    m.WindMeasurement: (Vector3Stamped, wind),
}

# sensor `type` in the parameter file -> ROS message type of its main topic
MESSAGE_TYPES = {'imu': Imu, 'pressure': FluidPressure, 'dvl': TwistWithCovarianceStamped,
                 'range': Range, 'gnss': NavSatFix, 'anemometer': Vector3Stamped}


def fill_message(msg, fields, path=''):
    """Set nested message fields from a dict (as written in scenario files); returns msg.
    Unknown field names raise ParameterError naming the full path."""
    for key, value in fields.items():
        if not hasattr(msg, key) or key.startswith('_'):
            raise ParameterError(path + key, value, 'a field of ' + type(msg).__name__)
        if isinstance(value, dict):
            fill_message(getattr(msg, key), value, f'{path}{key}.')
        else:
            current = getattr(msg, key)
            if isinstance(current, float):
                value = float(value)
            try:
                setattr(msg, key, value)
            except (TypeError, ValueError, AssertionError) as e:
                raise ParameterError(path + key, value, f'a value for {type(msg).__name__}.'
                                                        f'{key} ({e})') from None
    return msg


def message_type(name):
    """'geometry_msgs/msg/PoseStamped' (or 'geometry_msgs/PoseStamped') -> the class."""
    parts = name.split('/')
    if len(parts) == 2:
        parts = [parts[0], 'msg', parts[1]]
    if len(parts) != 3:
        raise ParameterError('type', name, 'pkg/msg/Type')
    try:
        return getattr(importlib.import_module(f'{parts[0]}.{parts[1]}'), parts[2])
    except (ImportError, AttributeError):
        raise ParameterError('type', name, 'an installed message type') from None
