"""The world around a vessel: water, current, wind, seabed and structures. No ROS imports.

The environment is configured from the `environment` section of a scenario (SI, NED, angles in rad):

    current: {speed: 0.3, direction: 1.5708,          # direction it flows TOWARDS, from north
              variation: {amplitude: 0.05, period: 300.0}}   # optional slow sinusoidal speed change
    wind: {speed: 12.0, direction: 2.53}              # true wind, direction it comes FROM
    seabed_depth: 15.0                                # [m] flat seabed, .inf for none
    walls: [{north: 20.0, east: 0.0, normal_heading: 3.1416}]   # vertical planes for range sonars
    water_density: 1025.0
    waves: {...}                                      # see environment/waves.py (hydrofoil)
"""
import math

import numpy as np

from ..models.equations import GRAVITY
from ..parameters import ParameterError, ParamReader
from .kernels import current_ned_at

ATMOSPHERIC_PRESSURE = 101325.0  # Pa


class Environment:
    def __init__(self, config=None, seed=0):
        p = ParamReader(config or {}, 'environment')
        self.water_density = p.number('water_density', 1025.0, low=0.0, low_open=True)
        self.air_density = p.number('air_density', 1.225, low=0.0, low_open=True)
        self.gravity = p.number('gravity', GRAVITY, low=0.0, low_open=True)
        self.atmospheric_pressure = p.number('atmospheric_pressure', ATMOSPHERIC_PRESSURE,
                                             low=0.0, low_open=True)
        current = p.section('current') or ParamReader({}, p.name('current'))
        self.current_speed = current.number('speed', 0.0, low=0.0)
        self.current_direction = current.number('direction', 0.0)
        variation = current.section('variation') or ParamReader({}, current.name('variation'))
        self.current_amplitude = variation.number('amplitude', 0.0, low=0.0)
        self.current_period = variation.number('period', 600.0, low=0.0, low_open=True)
        # The phase of the slow variation is the only random element of the world: seeded.
        self.current_phase = float(np.random.default_rng(seed).uniform(0.0, 2.0 * math.pi))
        # the current as the compiled models take it (current_ned_at)
        self.current_terms = (self.current_speed, self.current_amplitude, self.current_period,
                              self.current_phase, math.cos(self.current_direction),
                              math.sin(self.current_direction))
        wind = p.section('wind') or ParamReader({}, p.name('wind'))
        self.wind_speed = wind.number('speed', 0.0, low=0.0)
        self.wind_direction = wind.number('direction', 0.0)
        seabed = p.raw('seabed_depth', math.inf)
        if isinstance(seabed, bool) or not isinstance(seabed, (int, float)) or not seabed > 0.0:
            raise ParameterError('environment.seabed_depth', seabed, '> 0 (or .inf)')
        self.seabed_depth = float(seabed)
        walls = p.raw('walls', []) or []
        if not isinstance(walls, list):
            raise ParameterError('environment.walls', walls, 'a list of {north, east, '
                                                             'normal_heading}')
        self.walls = [_wall(ParamReader(w, f'environment.walls.{i}'))
                      for i, w in enumerate(walls)]
        waves = p.raw('waves', None)
        for sub in (p, current, variation, wind):
            sub.finish()
        self.waves = None
        if waves:
            from .waves import make_waves
            self.waves = make_waves(waves, seed=seed + 1, gravity=self.gravity)

    def current_ned(self, t, position=None):
        """Water velocity in NED [m/s] (uniform in space, slow sinusoid in time if configured)."""
        return current_ned_at(t, self.current_terms)

    def wind_ned(self, t):
        """True wind velocity vector in NED [m/s] (the air moves towards direction + pi)."""
        return np.array(self.wind_ne(t) + (0.0,))

    def wind_ne(self, t):
        """North and east components [m/s] of the true wind velocity, as floats."""
        to = self.wind_direction + math.pi
        return self.wind_speed * math.cos(to), self.wind_speed * math.sin(to)

    def altitude(self, position):
        """Height of a point above the seabed [m] (inf without a seabed)."""
        return self.seabed_depth - position[2]

    def range_to_walls(self, origin, direction):
        """Distance along a unit NED direction from `origin` to the nearest wall, or inf."""
        best = math.inf
        for point, normal in self.walls:
            denom = float(np.dot(direction, normal))
            if denom >= -1e-9:       # parallel, or facing away from the wall's front side
                continue
            d = float(np.dot(point - origin, normal)) / denom
            if 0.0 <= d < best:
                best = d
        return best

    def pressure(self, depth):
        """Absolute hydrostatic pressure at a depth [Pa]."""
        return self.atmospheric_pressure + self.water_density * self.gravity * max(depth, 0.0)


def _wall(p):
    heading = p.number('normal_heading', 0.0)   # direction the wall's face looks towards
    point = np.array([p.number('north', 0.0), p.number('east', 0.0), 0.0])
    p.finish()
    return point, np.array([math.cos(heading), math.sin(heading), 0.0])
