"""Pressure (depth) sensor: absolute pressure in Pa at the sensor's position. No ROS imports.

Keys: full_scale [Pa] (e.g. "300 psi"; the output saturates at [0, full_scale]), and either
accuracy (a fraction of full scale, read as a 2-sigma white-noise bound: sigma =
accuracy * full_scale / 2) or sigma [Pa]; plus the noise keys of noise.py (quantum, turn_on_bias,
bias_walk, bias_tau, scale_error) at the same level.
INTERPRETATION: "+-0.5 % accuracy, 300 psi" (docs/rov.md#pressure-sensor) is taken as absolute
full scale (psia), sigma = 0.0025 * 2.068 MPa = 5.17 kPa (about 0.51 m of seawater); bias off by
default. The value is env.pressure(depth of the sensor point) = atmosphere + rho g depth
(sensor_msgs/FluidPressure is absolute, docs/frames-and-units.md#pressure).
"""
import math


from .base import Sensor
from .measurements import PressureMeasurement
from ..parameters import ParameterError


class Pressure(Sensor):
    type = 'pressure'
    default_topic = 'pressure'
    default_frame = 'pressure_link'
    default_rate = 10.0

    def _configure(self, p):
        self.full_scale = p.number('full_scale', low=0.0, low_open=True)
        if p.has('accuracy') and p.has('sigma'):
            raise ParameterError(p.name('sigma'), p.raw('sigma'), 'only one of accuracy, sigma')
        if p.has('sigma'):
            sigma = p.number('sigma', low=0.0)
        else:
            sigma = p.number('accuracy', 0.0, low=0.0, high=1.0) * self.full_scale / 2.0
        self.noise = self.channel(p, 1, white_sigma=sigma, limits=(0.0, self.full_scale))
        self.variance = float(self.noise.variance[0])

    def _measure(self, truth, env, dt):
        roll, pitch = truth.euler[0], truth.euler[1]
        x, y, z = self.position
        cp = math.cos(pitch)
        # down component of the lever arm: third row of the body-to-NED rotation
        depth = truth.position[2] + (-math.sin(pitch) * x + cp * math.sin(roll) * y
                                     + cp * math.cos(roll) * z)
        value = self.noise.apply_floats([float(env.pressure(depth))], dt)[0]
        return PressureMeasurement(t=truth.t, pressure=value, variance=self.variance)
