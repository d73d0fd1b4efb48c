"""The error model of one sensor quantity (a vector of `size` axes). No ROS imports.

    measured = clip(quantise(dyn(truth) * (1 + s) + b + n), low, high)

- `dyn`: optional second-order sensor dynamics wn^2 / (s^2 + 2 zeta wn s + wn^2) per axis (rate
  gyros and accelerometers of the hydrofoil study), discretised exactly (matrix exponential, input
  held at the mean of the two samples over the interval): stable for any wn * dt, unit DC gain.
- `s`: scale-factor error, drawn once per axis from N(0, scale_error^2).
- `b`: bias = turn-on bias (drawn once from N(0, turn_on_bias^2)) evolving as a first-order
  Gauss-Markov process with correlation time `bias_tau` driven by white noise of density
  `bias_walk` [unit/sqrt(s)]; without `bias_tau` it is a pure random walk, Var growing as
  bias_walk^2 * t. Propagated with the exact discrete covariance (Maybeck; Gazebo's
  GaussianNoiseModel and UUV Simulator's IMU plugin use the same formula,
  docs/frames-and-units.md#sensor-noise-model).
- `n`: white noise, per-sample sigma, either given directly (`sigma`, Gazebo `stddev`), as a
  continuous Kalibr noise density (`density` [unit*sqrt(s)], sigma = density / sqrt(period), using
  the sensor's own sample period, i.e. its anti-alias bandwidth), or as `accuracy`.
  INTERPRETATION: a source's "accuracy +-X" is read as a 2-sigma bound on white noise,
  sigma = X / 2; bias terms stay off unless configured.
- quantisation to multiples of `quantum`, then saturation to [low, high] (`range`: X means +-X).

`variance` (white sigma^2 + quantum^2 / 12 per axis) is what the messages' covariances carry.

Speed: a sample works on Python floats (numpy's per-call cost on 3-vectors is most of the time,
for the same IEEE results), and a channel draws its normals from its own generator NORMAL_BLOCK
at a time: one generator stream gives the same numbers drawn in blocks or one by one, so the
samples are those of drawing per sample (the channel owns its generator).
"""
import math

import numpy as np

from ..parameters import ParameterError
from ..models.products import lag_update

NORMAL_BLOCK = 1024


def _same_step(dt, cached):
    """Sample intervals equal to rounding (k * period - (k - 1) * period varies in the last
    bits): reuse the discretisation instead of recomputing it every sample."""
    return cached is not None and abs(dt - cached) <= 1e-9 * cached


class SecondOrderLag:
    """Unit-gain second-order low-pass per axis, starting at rest at its first input."""

    def __init__(self, size, wn, zeta):
        self.wn, self.zeta = float(wn), float(zeta)
        self._x = None           # (2, size): output and its rate
        self._u = None
        self._dt = None
        self._ad = self._bd = None

    def _coefficients(self, dt):
        if not _same_step(dt, self._dt):
            from scipy.linalg import expm       # here: 0.25 s of start-up the others never need
            a = np.zeros((3, 3))
            a[0, 1] = 1.0
            a[1, 0] = -self.wn ** 2
            a[1, 1] = -2.0 * self.zeta * self.wn
            a[1, 2] = self.wn ** 2
            e = expm(a * dt)
            self._ad = np.ascontiguousarray(e[0:2, 0:2])
            self._bd, self._dt = np.ascontiguousarray(e[0:2, 2:3]), dt
        return self._ad, self._bd

    def __call__(self, u, dt):
        if self._x is None:
            self._x = np.vstack([u, np.zeros_like(u)])
            self._u = u
            return u.copy()
        ad, bd = self._coefficients(dt)
        self._x = lag_update(ad, bd, self._x, u, self._u)   # compiled: 1 us instead of 7
        self._u = u
        return self._x[0].copy()


class NoiseChannel:
    def __init__(self, size, period, rng, sigma=0.0, density=None, turn_on_bias=0.0,
                 bias_walk=0.0, bias_tau=math.inf, scale_error=0.0, quantum=0.0,
                 low=-math.inf, high=math.inf, wn=None, zeta=None):
        self.size = int(size)
        self.period = float(period)
        self._rng = rng
        self.sigma = float(sigma) if density is None else float(density) / math.sqrt(self.period)
        self.bias_walk = float(bias_walk)
        self.bias_tau = float(bias_tau)
        self.quantum = float(quantum)
        self.low, self.high = float(low), float(high)
        self._bias = (rng.standard_normal(self.size) * turn_on_bias).tolist()
        self._has_bias = turn_on_bias > 0.0 or self.bias_walk > 0.0
        self.scale = 1.0 + rng.standard_normal(self.size) * scale_error if scale_error > 0 else None
        self._scale = None if self.scale is None else self.scale.tolist()
        self._normals, self._next = [], 0
        self.dynamics = SecondOrderLag(self.size, wn, zeta) if wn is not None else None
        self._clip = math.isfinite(self.low) or math.isfinite(self.high)
        self._walk_dt = None
        self._phi = self._walk_sigma = 0.0
        self.variance = np.full(self.size, self.variance_for(self.sigma))
        self.variance.setflags(write=False)   # shared by every measurement of this channel

    def variance_for(self, sigma):
        """Variance of the output for a white sigma: sigma^2 plus the quantisation q^2 / 12."""
        return sigma * sigma + self.quantum * self.quantum / 12.0

    def _walk_coefficients(self, dt):
        if not _same_step(dt, self._walk_dt):
            if math.isfinite(self.bias_tau):
                self._phi = math.exp(-dt / self.bias_tau)
                var = -self.bias_walk ** 2 * self.bias_tau / 2.0 \
                    * math.expm1(-2.0 * dt / self.bias_tau)
            else:
                self._phi, var = 1.0, self.bias_walk ** 2 * dt
            self._walk_sigma, self._walk_dt = math.sqrt(var), dt
        return self._phi, self._walk_sigma

    @property
    def bias(self):
        """The current bias per axis (array)."""
        return np.array(self._bias)

    def _draw(self, n):
        """The next n standard normals of the channel's generator (floats)."""
        i = self._next
        if i + n > len(self._normals):
            self._normals = self._normals[i:] + self._rng.standard_normal(
                max(NORMAL_BLOCK, n)).tolist()
            i = 0
        self._next = i + n
        return self._normals[i:i + n]

    def apply(self, value, dt, sigma=None):
        """Measured value (array) for the true `value` (array of `size`); `dt` is the time since
        the last sample (bias and dynamics); `sigma` overrides the white sigma for this sample."""
        return np.array(self.apply_floats(np.asarray(value, dtype=float).tolist(), dt, sigma))

    def apply_floats(self, y, dt, sigma=None):
        """`apply` on a list of floats, returning a list."""
        if self.dynamics is not None:
            y = self.dynamics(np.array(y), dt).tolist()
        if self._scale is not None:
            y = [a * b for a, b in zip(y, self._scale)]
        s = self.sigma if sigma is None else sigma
        if self._has_bias:
            if self.bias_walk > 0.0:
                phi, w = self._walk_coefficients(dt)
                self._bias = [phi * b + w * z for b, z in zip(self._bias, self._draw(self.size))]
            if s > 0.0:     # (y + b) + s z: the bias, then the white noise
                y = [(a + b) + s * z for a, b, z in zip(y, self._bias, self._draw(self.size))]
            else:
                y = [a + b for a, b in zip(y, self._bias)]
        elif s > 0.0:
            y = [a + s * z for a, z in zip(y, self._draw(self.size))]
        if self.quantum > 0.0:
            q = self.quantum
            y = [round(a / q, 0) * q for a in y]     # round(., 0): half to even, as np.rint
        if self._clip:
            y = [_clip(a, self.low, self.high) for a in y]
        return y


def _clip(a, low, high):
    """np.clip of one float: the value unless beyond a bound (a tie keeps the value, its zero's
    sign included; NaN stays NaN)."""
    a = low if a < low else a
    return high if a > high else a


def noise_from_config(p, size, period, rng, white_sigma=None, limits=None):
    """A NoiseChannel from a ParamReader. A sensor that computes its own white sigma (pressure:
    accuracy of full scale) or saturation (pressure: full scale) passes them instead of the keys."""
    kw = {}
    if white_sigma is None:
        given = [k for k in ('sigma', 'density', 'accuracy') if p.has(k)]
        if len(given) > 1:
            raise_param(p, given[1], 'only one of sigma, density, accuracy')
        if p.has('sigma'):
            kw['sigma'] = p.number('sigma', low=0.0)
        elif p.has('density'):
            kw['density'] = p.number('density', low=0.0)
        elif p.has('accuracy'):
            kw['sigma'] = p.number('accuracy', low=0.0) / 2.0   # +-accuracy read as 2 sigma
    else:
        kw['sigma'] = white_sigma
    kw['turn_on_bias'] = p.number('turn_on_bias', 0.0, low=0.0)
    kw['bias_walk'] = p.number('bias_walk', 0.0, low=0.0)
    tau = p.optional_number('bias_tau', low=0.0, low_open=True)
    if tau is not None:
        kw['bias_tau'] = tau
    kw['scale_error'] = p.number('scale_error', 0.0, low=0.0, high=0.5)
    kw['quantum'] = p.number('quantum', 0.0, low=0.0)
    if limits is None:
        limits = _range(p)
    kw['low'], kw['high'] = limits
    wn = p.optional_number('wn', low=0.0, low_open=True)
    if wn is not None:
        kw['wn'], kw['zeta'] = wn, p.number('zeta', 0.7, low=0.0, high=10.0, low_open=True)
    return NoiseChannel(size, period, rng, **kw)


def _range(p):
    v = p.raw('range')
    if v is None:
        return -math.inf, math.inf
    if isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0:
        return -float(v), float(v)
    if isinstance(v, (list, tuple)) and len(v) == 2 and all(
            isinstance(e, (int, float)) and not isinstance(e, bool) for e in v) and v[0] < v[1]:
        return float(v[0]), float(v[1])
    raise_param(p, 'range', 'a number > 0 (meaning +-range) or [low, high] with low < high')


def raise_param(p, key, allowed):
    raise ParameterError(p.name(key), p.raw(key), allowed)
