"""Linear Airy waves: dispersion, kinematics, spectra, seeding and bad input."""
import math

import numpy as np
import pytest

from vessel_sim.environment.waves import make_waves, spectrum_density
from vessel_sim.environment.world import Environment
from vessel_sim.parameters import ParameterError

G = 9.81


def test_regular_wave_dispersion_and_direction():
    # P-W1 of the hydrofoil study: lambda = 150 ft -> omega = sqrt(g k) = 1.161 rad/s (32.2 ft/s^2)
    g = 32.2 * 0.3048
    w = make_waves({'type': 'regular', 'height': 0.6096, 'wavelength': 150 * 0.3048,
                    'direction': 0.0}, seed=0, gravity=g)
    assert w.omega[0] == pytest.approx(1.161, abs=1e-3)
    k = 2 * math.pi / (150 * 0.3048)
    assert w.wavenumber[0] == pytest.approx(k, rel=1e-12)
    # waves come from north: a crest at north = 0 at t = 0 is found further south later
    t = 1.0
    c = w.omega[0] / k
    assert w.elevation(t, -c * t, 0.0) == pytest.approx(0.3048, rel=1e-9)
    assert w.elevation(t, +c * t, 0.0) < 0.3048 * 0.99
    # one wavelength along the crest line (east) changes nothing
    assert w.elevation(0.3, 5.0, 17.0) == pytest.approx(w.elevation(0.3, 5.0, -3.0), abs=1e-12)


def test_orbital_velocity_is_airy():
    w = make_waves({'type': 'regular', 'height': 2.0, 'period': 8.0, 'direction': 0.5 * math.pi},
                   seed=0, gravity=G)
    a, om, k = 1.0, 2 * math.pi / 8.0, (2 * math.pi / 8.0) ** 2 / G
    # waves from east travel west: under a crest the water moves west with speed a w e^{-kd}
    d = 3.0
    vel = w.orbital_velocity(0.0, 0.0, 0.0, d)
    assert vel == pytest.approx([0.0, -a * om * math.exp(-k * d), 0.0], abs=1e-12)
    # vertical velocity at the surface equals d(eta)/dt (kinematic free-surface condition)
    t, h = 1.3, 1e-5
    deta = (w.elevation(t + h, 2.0, 4.0) - w.elevation(t - h, 2.0, 4.0)) / (2 * h)
    assert -w.orbital_velocity(t, 2.0, 4.0, 0.0)[2] == pytest.approx(deta, rel=1e-6)
    # continuity: du/dx + dw/dz = 0 (x along travel, z down)
    x, z = 3.0, 2.0

    def along(xx, zz):      # velocity along the travel direction (west) at x = -east
        return -w.orbital_velocity(t, 0.0, -xx, zz)[1]

    def down(xx, zz):
        return w.orbital_velocity(t, 0.0, -xx, zz)[2]
    dudx = (along(x + h, z) - along(x - h, z)) / (2 * h)
    dwdz = (down(x, z + h) - down(x, z - h)) / (2 * h)
    assert dudx + dwdz == pytest.approx(0.0, abs=1e-8)
    # above the calm level the velocity is held at its surface value
    surface = w.orbital_velocity(t, 1.0, 1.0, 0.0)
    assert w.orbital_velocity(t, 1.0, 1.0, -0.5) == pytest.approx(surface)


def test_vectorised_points_match_scalar_calls():
    w = make_waves({'type': 'irregular', 'significant_height': 1.2, 'peak_period': 5.5,
                    'components': 50}, seed=3, gravity=G)
    n, e, d = np.array([0.0, 10.0, -4.0]), np.array([1.0, 2.0, 3.0]), np.array([1.0, 1.7, 0.2])
    eta, vel = w.sample(2.0, n, e, d)
    for i in range(3):
        assert eta[i] == pytest.approx(w.elevation(2.0, n[i], e[i]), abs=1e-12)
        assert vel[i] == pytest.approx(w.orbital_velocity(2.0, n[i], e[i], d[i]), abs=1e-12)


@pytest.mark.parametrize('kind', ['ittc', 'pierson_moskowitz', 'jonswap'])
def test_spectrum_variance_is_hs_squared_over_16(kind):
    hs, tp = 1.5, 7.0
    omega = np.linspace(0.05, 30.0, 300000)
    m0 = np.trapezoid(spectrum_density(kind, omega, hs, tp), omega)
    # ITTC and P-M exactly; JONSWAP through the DNV normalisation (about 1 % for gamma = 3.3)
    assert m0 == pytest.approx(hs ** 2 / 16.0, rel=0.002 if kind != 'jonswap' else 0.02)


def test_pierson_moskowitz_peak_follows_hs():
    hs = 2.0
    omega = np.linspace(0.2, 3.0, 20001)
    peak = omega[np.argmax(spectrum_density('pierson_moskowitz', omega, hs))]
    # ITTC 1978: w_p = (4 B / 5)^(1/4), B = 3.11 / Hs^2 -> 1.11 rad/s at Hs = 2 m (0.4 sqrt(g/Hs))
    assert peak == pytest.approx((0.8 * 3.11 / hs ** 2) ** 0.25, rel=1e-3)
    assert peak == pytest.approx(0.4 * math.sqrt(G / hs), rel=0.02)


def test_irregular_record_variance_and_seed():
    cfg = {'type': 'irregular', 'spectrum': 'ittc', 'significant_height': 4 * 0.3048,
           'peak_period': 5.5, 'components': 200, 'omega_min': 0.3, 'omega_max': 3.0}
    w = make_waves(cfg, seed=7, gravity=G)
    # sum of a^2/2 = the spectrum's integral over the band, in closed form for the ITTC shape
    hs, wp4 = 4 * 0.3048, (2 * math.pi / 5.5) ** 4
    band = hs ** 2 / 16.0 * (math.exp(-1.25 * wp4 / 3.0 ** 4) - math.exp(-1.25 * wp4 / 0.3 ** 4))
    assert w.variance == pytest.approx(band, rel=0.005)
    t = np.arange(0.0, 2 * math.pi / (2.7 / 200), 0.1)       # one full repeat period
    eta = np.array([w.elevation(ti, 0.0, 0.0) for ti in t[::5]])
    assert np.var(eta) == pytest.approx(w.variance, rel=0.1)
    again = make_waves(cfg, seed=7, gravity=G)
    other = make_waves(cfg, seed=8, gravity=G)
    assert again.elevation(12.3, 4.0, 5.0) == w.elevation(12.3, 4.0, 5.0)
    assert other.elevation(12.3, 4.0, 5.0) != w.elevation(12.3, 4.0, 5.0)


def test_environment_builds_waves_and_rejects_bad_settings():
    env = Environment({'waves': {'type': 'regular', 'height': 1.0, 'period': 6.0}})
    assert env.waves.elevation(0.0, 0.0, 0.0) == pytest.approx(0.5)
    bad = [{'type': 'regular', 'height': -1.0, 'period': 5.0},
           {'type': 'regular', 'height': 1.0, 'period': 0.0},
           {'type': 'regular', 'height': 1.0},
           {'type': 'choppy', 'height': 1.0, 'period': 5.0},
           {'type': 'irregular', 'spectrum': 'foo', 'significant_height': 1.0, 'peak_period': 5},
           {'type': 'irregular', 'significant_height': 1.0, 'peak_period': 5, 'components': 0},
           {'type': 'irregular', 'significant_height': 1.0, 'peak_period': 5,
            'omega_min': 2.0, 'omega_max': 1.0},
           {'type': 'regular', 'height': 1.0, 'period': 5.0, 'hieght': 2.0}]
    for cfg in bad:
        with pytest.raises(ParameterError):
            make_waves(cfg, seed=0, gravity=G)


@pytest.mark.parametrize('direction,expected', [(0.0, 3.675), (math.pi, 1.352)])
def test_encounter_frequency_of_p_w1(direction, expected):
    """A craft at 60 ft/s heading north meets the P-W1 wave (lambda 150 ft) at w + kU in a head
    sea (waves from north) and |w - kU| in a following sea (docs/hydrofoil.md#scenarios)."""
    g, u = 32.2 * 0.3048, 60.0 * 0.3048
    w = make_waves({'type': 'regular', 'height': 0.6096, 'wavelength': 150 * 0.3048,
                    'direction': direction}, seed=0, gravity=g)
    t = np.arange(0.0, 200.0, 0.01)
    eta = np.array([w.elevation(ti, u * ti, 0.0) for ti in t])
    spectrum = np.abs(np.fft.rfft(eta * np.hanning(len(t))))
    freq = 2 * math.pi * np.fft.rfftfreq(len(t), 0.01)
    assert freq[np.argmax(spectrum)] == pytest.approx(expected, abs=0.02)
