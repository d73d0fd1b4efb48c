"""IMU: rate gyros, accelerometer (specific force) and an orientation source. No ROS imports.

Keys (each sub-section takes the noise keys of noise.py; an absent sub-section = not measured,
variance -1 in element 0, REP-145):
    gyro: {...}              body rates [rad/s]
    accelerometer: {...}     specific force at `position` [m/s^2]: f + w' x r + w x (w x r)
    angular_acceleration: auto | zero
        w' for the lever arm: truth.extra['angular_acceleration'] when the model provides it,
        else (auto) the backward difference of the true body rates between samples.
    attitude: {source: inclinometer | vertical_gyro, ...noise keys, range}
        inclinometer: gravity-referenced, roll = atan2(-f_y, -f_z),
        pitch = atan2(f_x, hypot(f_y, f_z)) from the true specific force at the sensor, so it
        also sees accelerations as an electrolytic inclinometer does; saturates at `range`.
        vertical_gyro: true roll and pitch plus the configured noise.
    heading: {...noise keys, max_tilt}
        compass / gyro compass; beyond `max_tilt` (tilt = acos(cos roll cos pitch)) the whole
        orientation is reported invalid (variance element 0 = -1), as a flux-gate compass
        reading is meaningless there. Without a heading sub-section the heading variance
        (element 2) is -1.
Output orientation is [roll, pitch, heading], heading in [0, 2 pi).
"""
import math

import numpy as np

from .base import Sensor, cross
from .measurements import ImuMeasurement

_UNAVAILABLE = np.array([-1.0, 0.0, 0.0])
_UNAVAILABLE.setflags(write=False)
_TWO_PI = 2.0 * math.pi
_ZERO3 = [0.0, 0.0, 0.0]


class Imu(Sensor):
    type = 'imu'
    default_topic = 'imu/data'
    default_frame = 'imu_link'
    default_rate = 100.0

    def _configure(self, p):
        self.gyro = self._optional_channel(p, 'gyro', 3)
        self.accel = self._optional_channel(p, 'accelerometer', 3)
        self.angular_acceleration = p.choice('angular_acceleration', ('auto', 'zero'), 'auto')
        self.attitude = self.heading = None
        self.attitude_source = None
        self.max_tilt = math.inf
        if p.has('attitude'):
            sub = self.section(p, 'attitude')
            self.attitude_source = sub.choice('source', ('inclinometer', 'vertical_gyro'),
                                              'inclinometer')
            self.attitude = self.channel(sub, 2)
        if p.has('heading'):
            sub = self.section(p, 'heading')
            if sub.has('max_tilt'):
                self.max_tilt = sub.number('max_tilt', low=0.0, low_open=True)
            self.heading = self.channel(sub, 1)
        self._lever = bool(np.any(self.position != 0.0))
        self._w_prev = None
        self._gyro_var = self.gyro.variance if self.gyro else _UNAVAILABLE
        self._accel_var = self.accel.variance if self.accel else _UNAVAILABLE
        if self.attitude is not None:
            head_var = self.heading.variance[0] if self.heading else -1.0
            self._orient_var = np.array([*self.attitude.variance, head_var])
            self._orient_var.setflags(write=False)
        else:
            self._orient_var = _UNAVAILABLE

    def _optional_channel(self, p, key, size):
        return self.channel(self.section(p, key), size) if p.has(key) else None

    def _specific_force_at_sensor(self, truth, dt):
        f = truth.specific_force
        w = truth.angular_velocity
        if self._lever:
            r = self.position
            wdot = truth.extra.get('angular_acceleration')
            if wdot is None:
                wdot = (w - self._w_prev) / dt if (self.angular_acceleration == 'auto'
                                                    and self._w_prev is not None) else None
            f = f + cross(w, cross(w, r))
            if wdot is not None:
                f = f + cross(wdot, r)
        self._w_prev = w
        return f

    def _measure(self, truth, env, dt):
        # Python floats from here on (noise.py: the same results, a fraction of the time)
        f = self._specific_force_at_sensor(truth, dt).tolist()
        euler = truth.euler.tolist()
        gyro = self.gyro.apply_floats(truth.angular_velocity.tolist(), dt) if self.gyro \
            else _ZERO3
        accel = self.accel.apply_floats(f, dt) if self.accel else _ZERO3
        return ImuMeasurement(t=truth.t, orientation=np.array(self._orientation(euler, f, dt)),
                              orientation_variance=self._orientation_variance(euler),
                              angular_velocity=np.array(gyro),
                              angular_velocity_variance=self._gyro_var,
                              linear_acceleration=np.array(accel),
                              linear_acceleration_variance=self._accel_var)

    def _orientation(self, euler, f, dt):
        if self.attitude is None:
            return _ZERO3
        if self.attitude_source == 'inclinometer':
            rp = [math.atan2(-f[1], -f[2]), math.atan2(f[0], math.hypot(f[1], f[2]))]
        else:
            rp = euler[0:2]
        rp = self.attitude.apply_floats(rp, dt)
        heading = 0.0
        if self.heading is not None:
            heading = self.heading.apply_floats(euler[2:3], dt)[0] % _TWO_PI
        return [rp[0], rp[1], heading]

    def _orientation_variance(self, euler):
        if self.max_tilt < math.inf:
            c = math.cos(euler[0]) * math.cos(euler[1])
            tilt = math.acos(max(-1.0, min(1.0, c)))
            if tilt > self.max_tilt:
                return _UNAVAILABLE
        return self._orient_var
