"""Single-beam range sensors: altimeter, forward range sonar, hydrofoil height sensor.
No ROS imports.

Keys: kind (altitude | forward | height), min_range, max_range [m], field_of_view [rad],
radiation (ultrasound | infrared), and the noise keys of noise.py at the same level.
    altitude: distance from the sensor point along the body z axis to the flat seabed.
    forward:  distance along the body x axis to the walls of the environment
              (env.range_to_walls); the seabed is not seen.
    height:   vertical height of the sensor point above the LOCAL water surface below it,
              -down - eta(t, north, east) with env.waves.elevation (eta positive up; calm
              water eta = 0): the hydrofoil study's H_HS "height of height sensor above
              instantaneous water surface" (docs/hydrofoil.md#sensors).
The range is taken along the acoustic axis (narrow beam); field_of_view is reported, not used in
the geometry. Detection uses the true distance: closer than min_range reads -inf, farther than
max_range (or nothing) +inf (REP-117); a detected range is clipped to [min_range, max_range].
"""
import math


from .base import Sensor, sensor_point
from .measurements import RangeMeasurement

_DEFAULTS = {'altitude': ('altitude', 'altimeter_link'), 'forward': ('range', 'sonar_link'),
             'height': ('height', 'height_sensor_link')}
_RADIATION = {'ultrasound': 0, 'infrared': 1}


class RangeSensor(Sensor):
    type = 'range'
    default_rate = 10.0

    def defaults(self, p):
        return _DEFAULTS.get(p.raw('kind'), _DEFAULTS['forward'])

    def _configure(self, p):
        self.kind = p.choice('kind', tuple(_DEFAULTS), 'forward')
        self.min_range = p.number('min_range', 0.0, low=0.0)
        self.max_range = p.number('max_range', math.inf, low=self.min_range, low_open=True)
        self.field_of_view = p.number('field_of_view', 0.0, low=0.0, high=math.pi)
        self.radiation_type = _RADIATION[p.choice('radiation', tuple(_RADIATION), 'ultrasound')]
        self.noise = self.channel(p, 1)
        self.variance = float(self.noise.variance[0])

    def true_range(self, truth, env):
        point, rot = sensor_point(truth, self.position)
        if self.kind == 'altitude':
            down = rot[2, 2]
            return env.altitude(point) / down if down > 1e-9 else math.inf
        if self.kind == 'forward':
            return env.range_to_walls(point, rot[:, 0])
        eta = 0.0 if env.waves is None else float(env.waves.elevation(truth.t, point[0], point[1]))
        return -point[2] - eta

    def _measure(self, truth, env, dt):
        d = self.true_range(truth, env)
        noisy = self.noise.apply_floats([float(d) if math.isfinite(d) else 0.0], dt)[0]
        if d < self.min_range:
            value = -math.inf
        elif d > self.max_range or not math.isfinite(d):
            value = math.inf
        else:
            value = min(max(float(noisy), self.min_range), self.max_range)
        return RangeMeasurement(t=truth.t, range=value, variance=self.variance,
                                min_range=self.min_range, max_range=self.max_range,
                                field_of_view=self.field_of_view,
                                radiation_type=self.radiation_type)
