"""Anemometer: apparent wind at the mast head. No ROS imports.

The apparent air velocity at the sensor is the true wind (env.wind_ned) minus the vessel's
velocity over ground at the sensor (v + w x r, from truth.velocity), in body axes; only its
horizontal body components are measured (a cup/vane or sonic anemometer in the deck plane).
Outputs: speed, and the angle the wind comes FROM relative to the bow, clockwise (0 = head wind,
+pi/2 = from starboard), wrapped to (-pi, pi]. Keys: speed: {...}, angle: {...} (noise keys of
noise.py); the reported velocity_body is rebuilt from the noisy speed and angle.
Note the container-ship report's beta_wr is the angle of the relative-wind VECTOR (180 deg = head
wind): beta_wr = angle + pi.
"""
import math

import numpy as np

from .base import Sensor, cross
from .measurements import WindMeasurement
from ..models.equations import rotation_ned_from_body, wrap_angle


class Anemometer(Sensor):
    type = 'anemometer'
    default_topic = 'weather/apparent_wind'
    default_frame = 'anemometer_link'
    default_rate = 1.0

    def _configure(self, p):
        self.speed_noise = self.channel(self.section(p, 'speed'), 1)
        self.angle_noise = self.channel(self.section(p, 'angle'), 1)
        self.variance = float(self.speed_noise.variance[0])

    def apparent_wind_body(self, truth, env):
        rot = rotation_ned_from_body(*truth.euler)
        v = truth.velocity + cross(truth.angular_velocity, self.position)
        return rot.T @ env.wind_ned(truth.t) - v

    def _measure(self, truth, env, dt):
        va = self.apparent_wind_body(truth, env)
        speed = math.hypot(va[0], va[1])
        angle = math.atan2(-va[1], -va[0])
        speed = max(0.0, float(self.speed_noise.apply(np.array([speed]), dt)[0]))
        angle = float(wrap_angle(self.angle_noise.apply(np.array([angle]), dt)[0]))
        velocity = np.array([-speed * math.cos(angle), -speed * math.sin(angle), 0.0])
        return WindMeasurement(t=truth.t, speed=speed, angle=angle, velocity_body=velocity,
                               variance=self.variance)
