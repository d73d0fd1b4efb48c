"""Doppler velocity log (bottom or water track) and speed log. No ROS imports.

Keys:
    mode: bottom | water
        bottom: velocity over ground at the sensor, body axes, v + w x r; valid only while the
        altitude (seabed distance along the body z axis from the sensor, a flat seabed) lies in
        [min_altitude, max_altitude] (bottom lock); outside it, bottom_lock is False, velocity NaN,
        variance -1, and the altitude reads -inf / +inf (REP-117).
        water: velocity through the water (truth.water_velocity + w x r), speed log or the water
        track of a ship's Doppler log; always valid, altitude +inf.
    axes: xyz | xy | x      measured axes; the others read 0 with variance -1 (x only: speed log)
    min_altitude, max_altitude [m]
    velocity: {...}         noise keys of noise.py, or a speed-dependent precision:
        precision [m/s] at precision_speed [m/s] (default 1), precision_floor [m/s] (default 0):
        sigma(|v|) = floor + (precision - floor) * |v| / precision_speed. Doppler precision is a
        one-sigma single-ping figure in DVL data sheets and grows with speed (the Stonefish
        simulator's DVL uses sigma = p |v| + sigma0; this project's reading:
        docs/rov.md#dvl-and-altitude).
    altitude: {...}         noise keys for the altitude output
    altitude_topic          publish the altitude as a Range on this topic (absent: not published)
    field_of_view [rad]     of that Range (default 60 deg: four beams 30 deg off vertical)
INTERPRETATION (docs/rov.md#dvl-and-altitude): "precision 0.3 cm/s at V = 1.0 m/s" -> precision
0.003 at 1 m/s; "accuracy +-0.4 %" -> scale_error 0.002 per axis (the 2-sigma reading of the
accuracy rule).
"""
import math

import numpy as np

from .base import Sensor, cross, sensor_point
from .measurements import RangeMeasurement, VelocityMeasurement

_AXES = {'xyz': (True, True, True), 'xy': (True, True, False), 'x': (True, False, False)}


class Dvl(Sensor):
    type = 'dvl'
    default_topic = 'dvl'
    default_frame = 'dvl_link'
    default_rate = 5.0

    def _configure(self, p):
        self.mode = p.choice('mode', ('bottom', 'water'), 'bottom')
        self.axes = np.array(_AXES[p.choice('axes', tuple(_AXES), 'xyz')])
        self.min_altitude = p.number('min_altitude', 0.0, low=0.0)
        self.max_altitude = p.number('max_altitude', math.inf, low=self.min_altitude,
                                     low_open=True)
        self.altitude_topic = p.string('altitude_topic', 'altitude') \
            if p.has('altitude_topic') else None
        self.field_of_view = p.number('field_of_view', math.radians(60.0), low=0.0,
                                      high=math.pi)
        vel = self.section(p, 'velocity')
        self.precision = None
        if vel.has('precision'):
            self.precision = vel.number('precision', low=0.0)
            self.precision_speed = vel.number('precision_speed', 1.0, low=0.0, low_open=True)
            self.precision_floor = vel.number('precision_floor', 0.0, low=0.0,
                                              high=self.precision)
            self.velocity_noise = self.channel(vel, 3, white_sigma=self.precision_floor)
        else:
            self.velocity_noise = self.channel(vel, 3)
        self.altitude_noise = self.channel(self.section(p, 'altitude'), 1)
        self._invalid_var = np.full(3, -1.0)
        self._lever = bool(np.any(self.position != 0.0))

    def _sigma(self, speed):
        return self.precision_floor + (self.precision - self.precision_floor) * speed \
            / self.precision_speed

    def _measure(self, truth, env, dt):
        v = truth.velocity if self.mode == 'bottom' else truth.water_velocity
        if self._lever:
            v = v + cross(truth.angular_velocity, self.position)
        sigma = None
        if self.precision is not None:
            sigma = self._sigma(math.sqrt(float(v @ v)))
        meas = self.velocity_noise.apply(v, dt, sigma=sigma)   # advances even without lock
        var = self.velocity_noise.variance if sigma is None else \
            np.full(3, self.velocity_noise.variance_for(sigma))
        lock, altitude = True, math.inf
        if self.mode == 'bottom':
            point, rot = sensor_point(truth, self.position)
            down = rot[2, 2]          # down component of the body z axis
            true_alt = env.altitude(point) / down if down > 1e-9 else math.inf
            noisy = self.altitude_noise.apply_floats(
                [float(true_alt) if math.isfinite(true_alt) else 0.0], dt)[0]
            if true_alt < self.min_altitude:
                lock, altitude = False, -math.inf
            elif true_alt > self.max_altitude or not math.isfinite(true_alt):
                lock, altitude = False, math.inf
            else:
                altitude = min(max(noisy, self.min_altitude), self.max_altitude)
        if not lock:
            return VelocityMeasurement(t=truth.t, velocity=np.full(3, math.nan),
                                       variance=self._invalid_var, bottom_lock=False,
                                       altitude=altitude)
        meas = np.where(self.axes, meas, 0.0)
        var = np.where(self.axes, var, -1.0)
        return VelocityMeasurement(t=truth.t, velocity=meas, variance=var, bottom_lock=True,
                                   altitude=float(altitude))

    def altitude_range(self, m):
        """The altitude of a DVL measurement as a Range (for `altitude_topic`)."""
        return RangeMeasurement(t=m.t, range=m.altitude,
                                variance=float(self.altitude_noise.variance[0]),
                                min_range=self.min_altitude, max_range=self.max_altitude,
                                field_of_view=self.field_of_view, radiation_type=0)

