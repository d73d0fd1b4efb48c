"""ROV station keeping: holds the pose of `setpoint/pose` from emulated sensors only.

    ros2 run vessel_control station_keeping --ros-args -r __ns:=/rov -p rate:=10.0

Navigation as the seed's vehicle does it: DVL bottom-track dead reckoning for the horizontal
position, depth from the pressure sensor, heading from the compass blended with the yaw-rate
gyro (vessel_control/laws/station_keeping.py). Setpoint: geometry_msgs/PoseStamped in `odom`
(ENU, z up: z = -depth), taking effect at its stamp; before the first one the vehicle holds the
position and heading it had at its first tick. Output: `cmd/wrench` (WrenchStamped, body FLU),
from the first tick at which the IMU (with a valid orientation), the DVL and the pressure sensor
have been heard. An IMU sample whose orientation is invalid (a compass tilted beyond its range)
gives no heading: the dead reckoning carries the heading on with the yaw-rate gyro.
The allocator's saturation is predicted with the same allocation law and thruster geometry
(params file), so anti-windup needs no message from another participant.
Parameters: vessel (rov), design_rate [1/s per axis: surge, sway, heave, yaw], integral_limit
[N, N, N, N m], heading_crossover [rad/s], launch_point [x east, y north in odom, m: where
the dead reckoning starts; default the origin], use_ground_truth (debugging: `odom` instead of
the dead reckoning), rate [Hz].
"""
import math

import numpy as np
from geometry_msgs.msg import PoseStamped, TwistWithCovarianceStamped, WrenchStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import FluidPressure

from vessel_sim import frames
from vessel_sim.models.base import ParameterError
from vessel_sim.models.thrusters import ThrusterSet
from vessel_sim.runtime.law import Law, stamp_ns
from vessel_sim.runtime.orientation import quaternion_problem

from ..laws.allocation import ThrustAllocator
from ..laws.station_keeping import DeadReckoning, Setpoint, StationKeepingLaw


def _finite_pose(msg):
    p, q = msg.pose.position, msg.pose.orientation
    if not all(math.isfinite(v) for v in (p.x, p.y, p.z)):
        return f'non-finite position {[p.x, p.y, p.z]}'
    problem = quaternion_problem(q.x, q.y, q.z, q.w)
    return f'orientation: {problem}' if problem else None


class StationKeeping(Law):
    node_name = 'station_keeping'

    def __init__(self, params, context):
        super().__init__(params, context)
        model = self.vessel_config('rov')['model']
        rates = params.vector('design_rate', 4, [0.5, 0.5, 0.5, 0.8])
        limits = params.vector('integral_limit', 4, [80.0, 80.0, 40.0, 20.0])
        crossover = params.number('heading_crossover', 0.2, low=0.0, low_open=True)
        # where the dead reckoning starts, in odom (ENU x east, y north [m]): the launch point
        # an operator enters; a vehicle of a world that does not start at the origin needs it
        launch = params.vector('launch_point', 2, [0.0, 0.0])
        self.use_truth = params.flag('use_ground_truth', False)
        inertia = [model[k] for k in ('inertia_surge', 'inertia_sway', 'inertia_heave',
                                      'inertia_yaw')]
        try:
            self.law = StationKeepingLaw(inertia, list(rates), list(limits))
        except ValueError as e:
            raise ParameterError('design_rate/integral_limit', [list(rates), list(limits)], str(e))
        thrusters = ThrusterSet(model['thrusters'], 'model.thrusters')
        self.allocator = ThrustAllocator(thrusters.configuration, thrusters.thrust_min,
                                         thrusters.thrust_max)
        self.nav = DeadReckoning(heading_crossover=crossover, north=launch[1], east=launch[0])
        self.scale = 1.0
        self.hold = None
        self.truth = None
        self.setpoints = self.schedule('setpoint/pose', PoseStamped, _finite_pose)
        self.orientation = self.subscribe_imu('imu/data', self._on_imu)
        self.subscribe('dvl', TwistWithCovarianceStamped, self._on_dvl)
        self.subscribe('pressure', FluidPressure, self._on_pressure)
        if self.use_truth:
            self.subscribe('odom', Odometry, self._on_odom)
        self.publish('cmd/wrench', WrenchStamped)

    # -- sensors (handed over at each tick in stamp order) ------------------------------------
    def _on_imu(self, msg):
        t = stamp_ns(msg.header.stamp) * 1e-9
        w = frames.flu_to_frd([msg.angular_velocity.x, msg.angular_velocity.y,
                               msg.angular_velocity.z])
        roll, pitch, heading = self.orientation.euler
        self.nav.imu(t, roll, pitch, heading if self.orientation.fresh else None, w)

    def _on_dvl(self, msg):
        v = msg.twist.twist.linear
        self.nav.dvl(stamp_ns(msg.header.stamp) * 1e-9, frames.flu_to_frd([v.x, v.y, v.z]))

    def _on_pressure(self, msg):
        self.nav.pressure(stamp_ns(msg.header.stamp) * 1e-9, msg.fluid_pressure)

    def _on_odom(self, msg):
        self.truth = msg

    # -- control ------------------------------------------------------------------------------
    def _estimate(self, t):
        nav = self.nav.state(t)
        if self.use_truth:
            p, o = self.truth.pose.pose.position, self.truth.pose.pose.orientation
            roll, pitch, heading = frames.marine_from_enu_quaternion([o.x, o.y, o.z, o.w])
            nav.north, nav.east, nav.depth, nav.heading = p.y, p.x, -p.z, heading
        return nav

    def compute(self, t_ns):
        t = t_ns * 1e-9
        nav = self._estimate(t)
        sp_msg = self.setpoints.current(t_ns)
        if sp_msg is not None:
            p, q = sp_msg.pose.position, sp_msg.pose.orientation
            _, _, heading = frames.marine_from_enu_quaternion([q.x, q.y, q.z, q.w])
            sp = Setpoint(north=p.y, east=p.x, depth=-p.z, heading=heading)
        else:
            if self.hold is None:
                self.hold = Setpoint(nav.north, nav.east, nav.depth, nav.heading)
            sp = self.hold
        X, Y, Z, N = self.law.update(t, nav, sp, self.scale)
        self.scale = self.allocator.update(t, np.array([X, Y, Z, N])).scale
        msg = WrenchStamped()
        msg.header.frame_id = self.frame('base_link')
        msg.wrench.force.x, msg.wrench.force.y, msg.wrench.force.z = X, -Y, -Z
        msg.wrench.torque.z = -N
        return [('cmd/wrench', msg)]
