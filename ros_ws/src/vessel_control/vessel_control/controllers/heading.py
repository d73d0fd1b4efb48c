"""Ship heading autopilot: holds or changes the heading of `setpoint/heading` from the emulated
gyro compass / rate-of-turn gyro and the Doppler log only.

    ros2 run vessel_control heading --ros-args -r __ns:=/ship -p rate:=10.0

Inputs: `imu/data` (sensor_msgs/Imu, ENU/FLU: heading from the orientation, rate of turn from
the z rate, converted to the marine frame here), `dvl` (geometry_msgs/TwistWithCovarianceStamped,
speed through the water for the speed-scaled gains). Setpoint: vessel_msgs/HeadingSetpoint,
taking effect at its stamp; before the first one the heading at the first tick is held.
Output: `cmd/control_surfaces` (rudder, ROS sign: positive turns the bow to starboard), from the
first tick at which the gyro compass (a valid orientation) and the Doppler log have been heard.
Parameters: k_prime, t_prime (nondimensional Nomoto pair, `scripts/identify`), length [m],
natural_frequency_prime, max_turn_rate_prime, rudder_max, rudder_rate (defaults from the ship's
parameter file). Law: vessel_control/laws/heading.py.
"""
import math

from geometry_msgs.msg import TwistWithCovarianceStamped
from vessel_msgs.msg import ControlSurfaces, HeadingSetpoint

from vessel_sim import frames
from vessel_sim.runtime.law import REJECTED, Law

from ..laws.heading import HeadingAutopilot

# 10/10 zig-zag of the ship model, speed-independent (scripts/identify prints them)
K_PRIME, T_PRIME = 1.96, 3.58


def _valid_setpoint(msg):
    if not (math.isfinite(msg.heading) and math.isfinite(msg.max_turn_rate)):
        return f'non-finite setpoint heading {msg.heading}, max_turn_rate {msg.max_turn_rate}'
    if msg.max_turn_rate < 0.0 or msg.max_turn_rate > 0.1:
        return f'max_turn_rate {msg.max_turn_rate} outside [0, 0.1] rad/s'
    return None


class Heading(Law):
    node_name = 'heading'

    def __init__(self, params, context):
        super().__init__(params, context)
        p = params
        model = self.vessel_config('ship')['model']
        self.law = HeadingAutopilot(
            k_prime=p.number('k_prime', K_PRIME, low=0.0, low_open=True),
            t_prime=p.number('t_prime', T_PRIME, low=0.0, low_open=True),
            length=p.number('length', float(model['length']), low=1.0),
            natural_frequency_prime=p.number('natural_frequency_prime', 0.9, low=0.0, high=10.0,
                                             low_open=True),
            max_turn_rate_prime=p.number('max_turn_rate_prime', 0.2, low=0.0, high=2.0,
                                         low_open=True),
            rudder_max=p.number('rudder_max', float(model['rudder_angle_max']), low=0.0,
                                high=1.0, low_open=True),
            rudder_rate=p.number('rudder_rate', float(model['rudder_rate_max']), low=0.0,
                                 high=1.0, low_open=True))
        self.yaw_rate = self.speed = None
        self.hold = None
        self.setpoints = self.schedule('setpoint/heading', HeadingSetpoint, _valid_setpoint)
        self.orientation = self.subscribe_imu('imu/data', self._on_imu)
        self.subscribe('dvl', TwistWithCovarianceStamped, self._on_dvl)
        self.publish('cmd/control_surfaces', ControlSurfaces)

    def _on_imu(self, msg):
        w = msg.angular_velocity
        self.yaw_rate = float(frames.flu_to_frd([w.x, w.y, w.z])[2])

    def _on_dvl(self, msg):
        v = msg.twist.twist.linear
        if not math.isfinite(v.x):
            return REJECTED
        self.speed = float(v.x)

    def compute(self, t_ns):
        heading = self.orientation.euler[2]
        sp = self.setpoints.current(t_ns)
        if sp is None and self.hold is None:
            self.hold = heading
        target, rate = (sp.heading, sp.max_turn_rate) if sp is not None else (self.hold, 0.0)
        rudder = self.law.update(t_ns * 1e-9, heading, self.yaw_rate, self.speed, target, rate)
        return [('cmd/control_surfaces', ControlSurfaces(rudder=float(rudder)))]
