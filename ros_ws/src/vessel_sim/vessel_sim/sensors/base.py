"""What every emulated sensor shares: rate, dropouts, fault windows, seeded randomness.

Common configuration keys of a `sensors.<name>` entry:
    type, topic, frame_id, rate [Hz], position [x, y, z] (body FRD lever arm from the model's
    reference point, m), dropout (probability that a sample is lost), faults
    ([{kind: dropout|freeze, start: s, end: s}], windows in simulation time, end exclusive).
Sensor axes are aligned with the body FRD axes.

`sample(truth, env)` is called at the sensor's rate (`due(t)` tells when). The noise processes
always advance, also on lost or frozen samples; a freeze repeats the last delivered measurement with
the new time stamp (nothing to repeat: None). Dropouts are drawn from their own generator, so a
dropout probability never changes the noise sequence.
"""
import dataclasses
import math

import numpy as np

from .noise import noise_from_config
from .params import derive_rng
from ..parameters import ParameterError, ParamReader
from ..models.equations import rotation_ned_from_body

FAULT_KINDS = ('dropout', 'freeze')


class Sensor:
    type = ''
    default_topic = ''
    default_frame = ''
    default_rate = 10.0

    def __init__(self, name, config, seed):
        self.name = name
        self.seed = seed
        p = ParamReader(config, f'sensors.{name}')
        p.choice('type', (self.type,), self.type)
        default_topic, default_frame = self.defaults(p)
        self.topic = p.string('topic', default_topic)
        self.frame_id = p.string('frame_id', default_frame)
        self.rate = p.number('rate', self.default_rate, low=0.0, high=10000.0, low_open=True)
        self.period = 1.0 / self.rate
        self.position = p.vector('position', 3, [0.0, 0.0, 0.0])
        self.dropout = p.number('dropout', 0.0, low=0.0, high=1.0)
        self.faults = _faults(p)
        self.rng = derive_rng(seed, name, 'dropout')
        self.status = 'ok'       # ok | dropout | fault:dropout | fault:freeze (last sample)
        self._last_t = None
        self._held = None
        self._next_tick = 0
        self._sections = []
        self._configure(p)
        for sub in [p] + self._sections:
            sub.finish()

    def defaults(self, p):
        """Default (topic, frame_id) of this type."""
        return self.default_topic, self.default_frame

    def _configure(self, p):
        """Read the type-specific keys (subclasses)."""

    def _measure(self, truth, env, dt):
        raise NotImplementedError

    def section(self, p, key):
        """Reader of a sub-section (an empty one when absent), checked for unknown keys at the end
        of construction."""
        sub = p.section(key) or ParamReader({}, p.name(key))
        self._sections.append(sub)
        return sub

    def channel(self, sub, size, **kw):
        """The noise channel configured by reader `sub` (see self.section), with its own
        generator derived from (seed, sensor name, section)."""
        return noise_from_config(sub, size, self.period,
                                 derive_rng(self.seed, self.name, sub.prefix), **kw)

    def due(self, t):
        """True when a sample is due at time t (samples at k * period); call once per step."""
        if t + 1e-9 >= self._next_tick * self.period:
            self._next_tick = math.floor((t + 1e-9) / self.period) + 1
            return True
        return False

    def sample(self, truth, env):
        """A measurement of `truth`, or None when the sample is lost."""
        t = truth.t
        dt = self.period if self._last_t is None or t <= self._last_t else t - self._last_t
        self._last_t = t
        m = self._measure(truth, env, dt)
        lost = self.dropout > 0.0 and self.rng.random() < self.dropout
        for kind, start, end in self.faults:
            if start <= t < end:
                self.status = 'fault:' + kind
                if kind == 'dropout' or self._held is None:
                    return None
                return dataclasses.replace(self._held, t=t)
        if lost:
            self.status = 'dropout'
            return None
        self.status = 'ok'
        self._held = m
        return m


def sensor_point(truth, r):
    """NED position of a point at body lever arm r, and the body-to-NED rotation."""
    rot = rotation_ned_from_body(*truth.euler)
    return truth.position + rot @ r, rot


def cross(a, b):
    """3-vector cross product (cheaper than np.cross for single vectors)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


def _faults(p):
    raw = p.raw('faults', [])
    if not isinstance(raw, list):
        raise ParameterError(p.name('faults'), raw, 'a list of {kind, start, end}')
    faults = []
    for i, f in enumerate(raw):
        fp = ParamReader(f, p.name(f'faults[{i}]'))
        kind = fp.choice('kind', FAULT_KINDS, None)
        start = fp.number('start', low=0.0)
        end = fp.number('end', low=start, low_open=True) if fp.has('end') else math.inf
        fp.finish()
        faults.append((kind, start, end))
    return faults
