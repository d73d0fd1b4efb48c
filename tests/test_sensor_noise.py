"""Noise channel statistics: white noise, bias processes, scale, quantisation, saturation, dynamics.

Each statistic is compared with the configured model with a tolerance of several standard errors
of the estimate (the generators are seeded, so the outcome is reproducible).
"""
import math

import numpy as np
import pytest

from vessel_sim.sensors.noise import NoiseChannel, noise_from_config
from vessel_sim.parameters import ParamReader


def rng(seed=0):
    return np.random.default_rng(seed)


def run(ch, value, n, dt):
    return np.array([ch.apply(value, dt) for _ in range(n)])


def test_white_sigma_mean_and_std():
    n = 20000
    ch = NoiseChannel(3, 0.01, rng(), sigma=0.1)
    out = run(ch, np.array([1.0, -2.0, 0.5]), n, 0.01)
    assert np.all(np.abs(out.mean(axis=0) - [1.0, -2.0, 0.5]) < 4 * 0.1 / math.sqrt(n))
    assert np.all(np.abs(out.std(axis=0) / 0.1 - 1.0) < 5 / math.sqrt(2 * n))
    np.testing.assert_allclose(ch.variance, 0.01)


def test_density_is_converted_with_the_sample_period():
    # Kalibr: sigma_d = density / sqrt(dt); 0.004 m/s^2/sqrt(Hz) at 100 Hz -> 0.04 m/s^2
    n = 20000
    ch = NoiseChannel(1, 0.01, rng(1), density=0.004)
    assert ch.sigma == pytest.approx(0.04)
    out = run(ch, np.zeros(1), n, 0.01)
    assert abs(out.std() / 0.04 - 1.0) < 5 / math.sqrt(2 * n)


def test_accuracy_is_a_two_sigma_bound():
    p = ParamReader({'accuracy': 0.2}, 'sensors.x.y')
    ch = noise_from_config(p, 1, 0.1, rng())
    assert ch.sigma == pytest.approx(0.1)
    out = run(ch, np.zeros(1), 20000, 0.1)
    assert 0.94 < np.mean(np.abs(out) <= 0.2) < 0.96     # 95.4 % inside +-2 sigma


def test_bias_random_walk_variance_grows_linearly():
    # 4000 independent axes, pure random walk: Var b(t) = q^2 t
    q, dt, axes = 0.01, 0.1, 4000
    ch = NoiseChannel(axes, dt, rng(2), bias_walk=q)
    var_at = {}
    for k in range(1, 101):
        ch.apply(np.zeros(axes), dt)
        if k in (25, 100):
            var_at[k * dt] = np.mean(ch.bias ** 2)
    tol = 5 * math.sqrt(2.0 / axes)
    for t, v in var_at.items():
        assert abs(v / (q * q * t) - 1.0) < tol, (t, v)


def test_gauss_markov_bias_reaches_its_stationary_variance():
    q, tau, dt, axes = 0.02, 2.0, 0.05, 4000
    ch = NoiseChannel(axes, dt, rng(3), bias_walk=q, bias_tau=tau)
    for _ in range(400):                     # 10 tau
        ch.apply(np.zeros(axes), dt)
    stationary = q * q * tau / 2.0
    assert abs(np.mean(ch.bias ** 2) / stationary - 1.0) < 5 * math.sqrt(2.0 / axes)
    # correlation over one tau is exp(-1)
    b0 = ch.bias.copy()
    for _ in range(40):
        ch.apply(np.zeros(axes), dt)
    rho = np.mean(b0 * ch.bias) / stationary
    assert abs(rho - math.exp(-1.0)) < 0.05


def test_turn_on_bias_and_scale_error_are_drawn_once():
    axes = 5000
    ch = NoiseChannel(axes, 0.1, rng(4), turn_on_bias=0.3, scale_error=0.01)
    a = ch.apply(np.full(axes, 2.0), 0.1)
    b = ch.apply(np.full(axes, 2.0), 0.1)
    np.testing.assert_array_equal(a, b)                       # constant in time
    offsets = a - 2.0                                         # = 2 s + b
    expected_std = math.sqrt(0.3 ** 2 + (2 * 0.01) ** 2)
    assert abs(offsets.std() / expected_std - 1.0) < 5 / math.sqrt(2 * axes)


def test_quantisation_step_visible_and_variance_matches():
    q, sigma = 0.05, 0.02
    ch = NoiseChannel(1, 0.1, rng(5), sigma=sigma, quantum=q)
    truths = np.random.default_rng(6).uniform(-3.0, 3.0, 40000)
    out = np.array([ch.apply(np.array([x]), 0.1)[0] for x in truths])
    steps = out / q
    np.testing.assert_allclose(steps, np.round(steps), atol=1e-9)
    assert np.min(np.diff(np.unique(out))) == pytest.approx(q)
    err = out - truths
    assert ch.variance[0] == pytest.approx(sigma ** 2 + q * q / 12.0)
    assert abs(err.var() / ch.variance[0] - 1.0) < 0.04
    # noise-free: nearest multiple
    ch0 = NoiseChannel(1, 0.1, rng(), quantum=q)
    assert ch0.apply(np.array([0.123]), 0.1)[0] == pytest.approx(0.10)


def test_saturation_clips_at_the_range():
    p = ParamReader({'range': 0.5, 'sigma': 0.01}, 'sensors.x.y')
    ch = noise_from_config(p, 2, 0.1, rng())
    out = ch.apply(np.array([3.0, -3.0]), 0.1)
    np.testing.assert_array_equal(out, [0.5, -0.5])


def test_second_order_dynamics_step_response():
    wn, zeta, dt = 20.0, 0.5, 0.005
    ch = NoiseChannel(1, dt, rng(), wn=wn, zeta=zeta)
    ch.apply(np.zeros(1), dt)                 # starts at rest at 0
    ys = np.array([ch.apply(np.ones(1), dt)[0] for _ in range(400)])
    t = np.arange(1, 401) * dt - dt / 2       # the input is averaged over the first interval
    wd = wn * math.sqrt(1 - zeta ** 2)
    analytic = 1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta ** 2)
                                             * np.sin(wd * t))
    assert np.max(np.abs(ys - analytic)) < 0.01
    overshoot = math.exp(-zeta * math.pi / math.sqrt(1 - zeta ** 2))
    assert ys.max() - 1.0 == pytest.approx(overshoot, abs=0.005)
    assert ys[-1] == pytest.approx(1.0, abs=1e-4)


def test_second_order_dynamics_stable_for_coarse_sampling():
    ch = NoiseChannel(1, 0.1, rng(), wn=500.0, zeta=0.3)   # wn * dt = 50
    ch.apply(np.zeros(1), 0.1)
    ys = [ch.apply(np.ones(1), 0.1)[0] for _ in range(50)]
    assert np.all(np.isfinite(ys)) and abs(ys[-1] - 1.0) < 1e-9
