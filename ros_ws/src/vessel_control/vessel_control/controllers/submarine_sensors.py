"""What the submarine's controllers know from the emulated sensors (message handling only).

Depth from the absolute pressure (atmosphere + rho g depth, docs/frames-and-units.md), attitude
from the vertical gyro, body rates from the rate gyros, specific force from the accelerometer,
surge through the water from the speed log (`dvl`, water track), and the heave velocity from the
complementary filter of vessel_control/laws/heave_estimator.py. The IMU is subscribed before the
pressure, so that at equal stamps the filter sees the IMU sample first. A sample with non-finite
values is rejected (reported, the last valid value held), so each input counts as heard from
its first valid sample on; an invalid orientation holds the last valid one (Law.subscribe_imu).
Parameters: water_density [kg/m^3], atmospheric_pressure [Pa], depth_filter_bandwidth [rad/s].
"""
import math

import numpy as np
from geometry_msgs.msg import TwistWithCovarianceStamped
from sensor_msgs.msg import FluidPressure

from vessel_sim import frames
from vessel_sim.models.base import GRAVITY
from vessel_sim.runtime.law import REJECTED, stamp_ns

from ..laws.heave_estimator import HeaveEstimator


class SubmarineSensors:
    def __init__(self, law):
        p = law.params
        self.law = law
        self.rho = p.number('water_density', 1025.0, low=900.0, high=1100.0)
        self.p_atm = p.number('atmospheric_pressure', 101325.0, low=0.0)
        bandwidth = p.number('depth_filter_bandwidth', 0.3, low=0.0, low_open=True)
        self.estimator = HeaveEstimator(bandwidth=bandwidth)
        self.rates = np.zeros(3)    # p, q, r [rad/s]
        self.specific_force = np.array([0.0, 0.0, -GRAVITY])
        self.surge = None
        self.depth = None
        self.orientation = law.subscribe_imu('imu/data', self._on_imu)
        law.subscribe('pressure', FluidPressure, self._on_pressure)
        law.subscribe('dvl', TwistWithCovarianceStamped, self._on_dvl)

    @property
    def euler(self):
        """Roll, pitch, heading [rad]: the last valid orientation."""
        return self.orientation.euler

    def _on_imu(self, msg):
        w = [msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z]
        a = [msg.linear_acceleration.x, msg.linear_acceleration.y, msg.linear_acceleration.z]
        if not all(math.isfinite(v) for v in w + a):
            return self.law.reject('rejected imu/data', 'non-finite rates or acceleration')
        self.rates = frames.flu_to_frd(w)
        self.specific_force = frames.flu_to_frd(a)

    def _on_pressure(self, msg):
        if not math.isfinite(msg.fluid_pressure):
            return self.law.reject('rejected pressure', 'non-finite pressure')
        self.depth = (msg.fluid_pressure - self.p_atm) / (self.rho * GRAVITY)
        if self.euler is not None:
            self.estimator.update(stamp_ns(msg.header.stamp) * 1e-9, self.depth, self.euler,
                                  self.specific_force)

    def _on_dvl(self, msg):
        u = msg.twist.twist.linear.x       # FLU x = FRD x
        if not math.isfinite(u):
            return REJECTED
        self.surge = u

    def heave_velocity(self):
        return self.estimator.heave_velocity(self.euler[0], self.euler[1], self.surge)
