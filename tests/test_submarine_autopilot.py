"""Depth/pitch LQR autopilot on the plant (pure Python closed loop, true states)."""
import math

import numpy as np
import pytest

from vessel_sim.models.base import ParameterError
from vessel_sim.environment.world import Environment
from vessel_sim.models.submarine import SubmarineModel
from vessel_control.laws.heave_pitch_model import heave_pitch_model
from vessel_control.laws.lqr_depth_pitch import DepthPitchLQR

from submarine_closed_loop import FT, lqr, params, simulate

U15 = 25.33 * FT


def steady(r, t0=200.0):
    return r['t'] >= t0


@pytest.mark.parametrize('mode', ['drurey1975', 'full'])
def test_20_ft_depth_change_at_15_kn_is_made_and_held(mode):
    r = simulate(250.0, autopilot=lqr(mode), depth_change=20 * FT)
    late = steady(r)
    depth_ft = r['depth'] / FT
    assert np.all(np.abs(depth_ft[late] - 20.0) < 1.0)          # made and held
    assert depth_ft.max() < 25.0                                 # no large overshoot
    assert np.all(np.abs(np.degrees(r['pitch'][late])) < 1.0)
    assert np.ptp(depth_ft[late]) < 0.2                          # settled, no limit cycle
    if mode == 'full':
        assert np.all(np.abs(depth_ft[late] - 20.0) < 0.5)
        assert np.all(np.abs(np.degrees(r['pitch'][late])) < 0.5)


def test_full_mode_integral_action_finds_the_asymmetry_trim_planes():
    # Z*, M* were built so that level flight needs ds = +0.5 deg, db = -4 deg (params file)
    r = simulate(250.0, autopilot=lqr('full'))
    late = steady(r)
    assert np.degrees(r['stern'][late]).mean() == pytest.approx(0.5, abs=0.15)
    assert np.degrees(r['fairwater'][late]).mean() == pytest.approx(-4.0, abs=0.3)


def true_closed_loop_max_real(C, D, E, zq_term):
    law = DepthPitchLQR(params(), 'drurey1975', C, D, E, zq_term=zq_term)
    plant = heave_pitch_model(params(), U15, full=True, zq_term='corrected')
    return max(np.linalg.eigvals(plant.A - plant.B @ law.riccati_gain(U15)).real)


@pytest.mark.parametrize('zq_term', ['thesis', 'corrected'])
def test_reduced_design_is_unstable_on_the_real_boat_with_weak_weights(zq_term):
    # docs/submarine.md#drurey1975-mode: the reduced model drives depth by plane lift; only the
    # high pitch weight (D = 3000) gives a design that is stable on the boat with
    # z_dot = w - U theta.
    assert true_closed_loop_max_real(1.0, 100.0, 1.0, zq_term) > 0.0
    assert true_closed_loop_max_real(10.0, 3000.0, 1.0, zq_term) < -0.05


def test_weak_weighting_pitches_the_wrong_way_with_both_planes_far_down():
    # Thesis S6 (C, D, E = 1, 100, 1; no limiter; 10 ft deeper): the boat pitches in the wrong
    # direction and both planes run to large negative angles (-80/-50 deg unconstrained).
    wide = {'model.stern_planes.limit': '89 deg', 'model.fairwater_planes.limit': '89 deg'}
    r = simulate(20.0, autopilot=lqr('drurey1975', 1.0, 100.0, 1.0, limiter=False,
                                     plane_limit=math.radians(89.0)),
                 depth_change=10 * FT, overrides=wide)
    assert np.degrees(r['pitch']).max() > 10.0               # bow up although ordered deeper
    assert r['depth'].min() < -5 * FT                        # and it rises
    assert np.degrees(r['stern']).min() < -45.0 and np.degrees(r['fairwater']).min() < -45.0


def test_drurey_gains_follow_the_speed_schedule():
    law = lqr('drurey1975')
    g15 = law.riccati_gain(U15)
    g10 = law.riccati_gain(U15 * 10.0 / 15.0)
    # K ~ U^-2 or U^-3 and B ~ U^2: the depth and pitch gains scale as U^0, rate gains ~ U^-1
    np.testing.assert_allclose(g10[:, [0, 2]], g15[:, [0, 2]], rtol=1e-9)
    np.testing.assert_allclose(g10[:, [1, 3]], g15[:, [1, 3]] * 1.5, rtol=1e-9)


def test_error_limiter_clips_depth_and_pitch_errors():
    law = lqr('drurey1975')
    assert law.errors(100.0, 0.5, 0.0, 0.0) == pytest.approx((2 * FT, math.radians(10.0)))
    law_off = lqr('drurey1975', limiter=False)
    assert law_off.errors(100.0, 0.5, 0.0, 0.0) == pytest.approx((100.0, 0.5))


def test_plane_orders_respect_the_limit_and_reject_non_finite_input():
    law = lqr('full', plane_limit=math.radians(20.0))
    for _ in range(50):
        ds, db = law.update(0.0, 0.0, 0.0, 0.0, 0.0, U15, 1000.0)
        assert abs(ds) <= math.radians(20.0) + 1e-12 and abs(db) <= math.radians(20.0) + 1e-12
    with pytest.raises(ValueError):
        law.update(0.0, float('nan'), 0.0, 0.0, 0.0, U15, 0.0)


@pytest.mark.parametrize('kw', [{'mode': 'pid'}, {'C': 0.0}, {'D': -1.0}, {'filter_tau': -1.0},
                                {'zq_term': 'other'}])
def test_invalid_autopilot_parameter_raises(kw):
    args = dict({'mode': 'drurey1975'}, **kw)
    mode = args.pop('mode')
    with pytest.raises(ParameterError):
        DepthPitchLQR(params(), mode, **args)


def test_design_model_rejects_a_broken_parameter_set():
    p = dict(params())
    p['coefficients'] = dict(p['coefficients'], Zw='lots')
    with pytest.raises(ParameterError):
        heave_pitch_model(p, U15)
    assert SubmarineModel(params()).mass > 0 and Environment({})
