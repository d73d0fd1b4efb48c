"""Depth rate and body heave velocity from the emulated sensors (no ROS).

The submarine measures no heave velocity (docs/submarine.md#heave-velocity-estimate). A
second-order complementary filter blends the pressure depth (low frequencies) with the vertical
acceleration from the accelerometer and attitude (high frequencies), so the rate estimate has no
filter lag:
    z_hat' = v_hat + 2 zeta wn (z - z_hat),   v_hat' = a_down + wn^2 (z - z_hat)
with a_down = (R f)_z + g, f the specific force in body axes. A constant accelerometer bias b
(earth-down component) biases the rate estimate by +2 zeta b / wn. The body heave velocity
follows from the kinematics z_dot = -u sin(theta) + v cos(theta) sin(phi) + w cos(theta) cos(phi)
with the speed log's u and v = 0 (no sway measurement).
"""
import math

import numpy as np

from vessel_sim.models.equations import GRAVITY, rotation_ned_from_body
from vessel_sim.parameters import ParameterError


class HeaveEstimator:
    def __init__(self, bandwidth=0.3, damping=0.9, gravity=GRAVITY):
        if not (math.isfinite(bandwidth) and bandwidth > 0.0):
            raise ParameterError('depth_filter_bandwidth', bandwidth, '> 0 rad/s')
        if not (math.isfinite(damping) and damping > 0.0):
            raise ParameterError('depth_filter_damping', damping, '> 0')
        self.wn, self.zeta, self.g = float(bandwidth), float(damping), float(gravity)
        self.depth = None
        self.rate = 0.0
        self.t = None

    def update(self, t, depth, euler, specific_force):
        """Advance to time t with a depth sample [m] and the latest attitude/specific force."""
        if self.depth is None:
            self.depth, self.t = float(depth), float(t)
            return
        dt = float(t) - self.t
        if dt <= 0.0:
            return
        a_down = float((rotation_ned_from_body(*euler) @ np.asarray(specific_force))[2]) + self.g
        err = float(depth) - self.depth
        # semi-implicit Euler; dt * wn << 1 at the sensor rates used here
        self.rate += dt * (a_down + self.wn ** 2 * err)
        self.depth += dt * (self.rate + 2.0 * self.zeta * self.wn * err)
        self.t = float(t)

    def heave_velocity(self, roll, pitch, surge):
        """Body w [m/s] from the estimated depth rate, the attitude and the surge speed."""
        c = math.cos(pitch) * math.cos(roll)
        return (self.rate + surge * math.sin(pitch)) / max(c, 0.1)
