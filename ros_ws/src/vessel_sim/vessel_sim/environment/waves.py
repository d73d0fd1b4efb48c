"""Linear (Airy) deep-water waves: one regular wave or an irregular long-crested sea. No ROS.

Configured from the `waves:` entry of a scenario's environment (SI, rad):

    waves: {type: regular, height: 0.61, period: 5.41, direction: 0.0, phase: 0.0}
    waves: {type: irregular, spectrum: ittc, significant_height: 1.22, peak_period: 5.5,
            components: 200, omega_min: 0.3, omega_max: 3.0, direction: 0.0}

- `direction` is where the waves come FROM, clockwise from north (like wind): a craft heading
  north meets a head sea with direction 0.
- `height` is crest to trough (amplitude = height / 2); a regular wave may give `wavelength`
  instead of `period` (deep water: omega^2 = g k).
- Spectra, by significant height Hs and peak period Tp (omega_p = 2 pi / Tp):
  `ittc` (ITTC two-parameter / Bretschneider) S = 5/16 Hs^2 wp^4 w^-5 exp(-1.25 (wp/w)^4);
  `pierson_moskowitz` the same shape with wp fixed by Hs (fully developed sea, ITTC 1978:
  S = A w^-5 exp(-B w^-4), B = 3.11/Hs^2 [m^2], A = 5/16 Hs^2 wp^4, wp^4 = B/1.25);
  `jonswap` the ITTC shape times gamma^exp(-(w - wp)^2 / (2 s^2 wp^2)), s = 0.07 below wp,
  0.09 above, normalised by (1 - 0.287 ln gamma) (DNV-RP-C205 3.5.5), default gamma 3.3.
- An irregular sea is the sum of `components` regular waves at the mid-points of equal bins of
  [omega_min, omega_max], amplitude sqrt(2 S(w) dw), phases uniform in [0, 2 pi) from
  numpy.random.default_rng(seed). The record repeats after 2 pi / dw (465 s for 200 components
  over 0.3-3.0 rad/s).
- Orbital velocity of the water particles at a point `depth` below the calm surface (positive
  down): amplitude a w exp(-k depth), horizontal along the travel direction in phase with the
  elevation, vertical 90 deg ahead. Above the calm surface (depth < 0, inside a crest) the
  velocity is held at its surface value (no exponential growth; a simple stretching choice).
"""
import math

import numpy as np

from ..parameters import ParamReader

SPECTRA = ('ittc', 'pierson_moskowitz', 'jonswap')


class WaveField:
    """A sum of long-crested regular components sharing one travel direction."""

    def __init__(self, amplitude, omega, phase, direction_from, gravity):
        self.amplitude = np.asarray(amplitude, dtype=float)
        self.omega = np.asarray(omega, dtype=float)
        self.phase = np.asarray(phase, dtype=float)
        self.wavenumber = self.omega ** 2 / gravity          # deep-water dispersion
        travel = direction_from + math.pi
        self.cos_dir, self.sin_dir = math.cos(travel), math.sin(travel)
        self.velocity_amplitude = self.amplitude * self.omega
        # the sea as the compiled models take it (kernels.sample_points)
        self.terms = (self.amplitude, self.omega, self.phase, self.wavenumber,
                      self.velocity_amplitude, self.cos_dir, self.sin_dir)

    def elevation(self, t, north, east):
        """Surface elevation above the calm level [m] (positive up) at the given point(s)."""
        return self._points(t, north, east, 0.0, False)[0]

    def orbital_velocity(self, t, north, east, depth):
        """Water-particle velocity in NED [m/s] at point(s) `depth` below the calm surface;
        shape (..., 3) for points of shape (...)."""
        return self.sample(t, north, east, depth)[1]

    def sample(self, t, north, east, depth):
        """(elevation, NED orbital velocity) at the same points, sharing the trigonometry."""
        return self._points(t, north, east, depth, True)

    def _points(self, t, north, east, depth, velocity):
        from ..models.jit import wave_points
        points = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (north, east, depth)))
        shape = points[0].shape
        n, e, d = (np.array(v, dtype=float).ravel() for v in points)   # writable, contiguous
        eta, vel = wave_points(float(t), n, e, d, velocity, *self.terms)
        return eta.reshape(shape), vel.reshape(shape + (3,))

    @property
    def variance(self):
        """Variance of the elevation record [m^2] (sum of a^2 / 2)."""
        return float(np.sum(self.amplitude ** 2) / 2.0)


def spectrum_density(kind, omega, significant_height, peak_period=None, gamma=3.3):
    """One-sided wave spectrum S(omega) [m^2 s] (see the module docstring)."""
    w = np.asarray(omega, dtype=float)
    hs = significant_height
    if kind == 'pierson_moskowitz':
        wp4 = 3.11 / hs ** 2 / 1.25
    else:
        wp4 = (2.0 * math.pi / peak_period) ** 4
    s = 5.0 / 16.0 * hs ** 2 * wp4 / w ** 5 * np.exp(-1.25 * wp4 / w ** 4)
    if kind == 'jonswap':
        wp = wp4 ** 0.25
        sigma = np.where(w <= wp, 0.07, 0.09)
        s = s * (1.0 - 0.287 * math.log(gamma)) * gamma ** np.exp(
            -(w - wp) ** 2 / (2.0 * sigma ** 2 * wp ** 2))
    return s


def make_waves(config, seed, gravity):
    """A WaveField from a scenario's `waves:` mapping (see the module docstring)."""
    p = ParamReader(dict(config), 'environment.waves')
    kind = p.choice('type', ('regular', 'irregular'), 'regular')
    direction = p.number('direction', 0.0)
    if kind == 'regular':
        height = p.number('height', None, low=0.0)
        if p.has('wavelength'):
            length = p.number('wavelength', None, low=0.0, low_open=True)
            omega = math.sqrt(gravity * 2.0 * math.pi / length)
        else:
            omega = 2.0 * math.pi / p.number('period', None, low=0.0, low_open=True)
        phase = p.number('phase', 0.0)
        p.finish()
        return WaveField([height / 2.0], [omega], [phase], direction, gravity)
    spectrum = p.choice('spectrum', SPECTRA, 'ittc')
    hs = p.number('significant_height', None, low=0.0, low_open=True)
    tp = None
    if spectrum != 'pierson_moskowitz':
        tp = p.number('peak_period', None, low=0.0, low_open=True)
    gamma = p.number('gamma', 3.3, low=1.0) if spectrum == 'jonswap' else 3.3
    n = p.integer('components', 200, low=1)
    w_min = p.number('omega_min', 0.3, low=0.0, low_open=True)
    w_max = p.number('omega_max', 3.0, low=w_min, low_open=True)
    p.finish()
    dw = (w_max - w_min) / n
    omega = w_min + (np.arange(n) + 0.5) * dw
    amplitude = np.sqrt(2.0 * spectrum_density(spectrum, omega, hs, tp, gamma) * dw)
    phase = np.random.default_rng(seed).uniform(0.0, 2.0 * math.pi, n)
    return WaveField(amplitude, omega, phase, direction, gravity)
