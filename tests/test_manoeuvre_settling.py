"""Spiral steps that move on once settled: the trailing-slope criterion, the step sequence, and
the container ship's slow yaw mode that the criterion is sized for (library mode, no ROS)."""
import math

import numpy as np
import pytest

from vessel_sim import manoeuvres as mv
from vessel_sim.config import load_vessel_config
from vessel_sim.environment.world import Environment
from vessel_sim.metrics import ship as ms
from vessel_sim.parameters import ParameterError
from vessel_sim.models.ship import ShipModel

KN = 1852.0 / 3600.0


@pytest.fixture(scope='module')
def model():
    return ShipModel(load_vessel_config('ship')['model'])


def test_trailing_slopes_of_a_line_and_a_parabola():
    t = np.arange(0.0, 100.0, 0.5)
    s = mv.trailing_slopes(t, 3.0 - 0.2 * t, 10.0)
    assert np.all(np.isnan(s[t < 10.0])) and np.allclose(s[t >= 10.0], -0.2, atol=1e-9)
    # the least-squares slope of t^2 over an evenly sampled window is the derivative at its
    # middle, 2 (t - W/2)
    s = mv.trailing_slopes(t + 5000.0, (t + 5000.0) ** 2, 10.0)
    assert np.allclose(s[t >= 10.0], 2.0 * (t[t >= 10.0] + 5000.0 - 5.0), rtol=1e-9)


def test_settled_needs_two_windows_below_the_rate_at_every_sample():
    t = np.arange(0.0, 80.5, 0.5)
    flat = 5.0 + 1e-4 * t
    first = t <= 40.0
    assert mv.settled(t[first], flat[first], 1e-3, 20.0)
    assert not mv.settled(t[t < 40.0], flat[t < 40.0], 1e-3, 20.0)   # less than two windows
    assert not mv.settled(t[first], flat[first], 5e-5, 20.0)          # slope above the rate
    bump = flat + np.where(np.abs(t - 25.0) < 2.0, 0.5, 0.0)
    assert not mv.settled(t[first], bump[first], 1e-3, 20.0)          # within the last window
    assert mv.settled(t, bump, 1e-3, 20.0)                            # two windows later


def test_step_sequence_fixed_settled_and_held_to_the_limit():
    ticks = np.arange(0.0, 400.0, 0.5)
    fixed = mv.StepSequence(3, 100.0)
    index = [fixed.update(t, 0.0) for t in ticks]
    assert [ticks[index.index(k)] for k in range(3)] == [0.0, 100.0, 200.0]
    assert [f[2] for f in fixed.finished] == [None, None]
    # a quantity that is steady from the start settles after two windows (2 x 20 s); one still
    # ramping is held for the whole `hold` and recorded as unsettled; the last step never ends
    seq = mv.StepSequence(3, 100.0, settle_rate=1e-3, settle_window=20.0)
    index = []
    for t in ticks:
        step_start = seq.start if seq.start is not None else 0.0
        index.append(seq.update(t, 0.01 * (t - step_start) if seq.index == 1 else 1.0))
    assert seq.finished == [(0.0, 40.0, True), (40.0, 140.0, False)]
    assert index[-1] == 2


@pytest.mark.parametrize('kw', [{'hold': 0.0}, {'settle_rate': -1.0},
                                {'settle_rate': 1e-3, 'settle_window': 0.0},
                                {'settle_rate': 1e-3, 'settle_window': 60.0}])
def test_step_sequence_rejects_bad_parameters(kw):
    args = dict({'hold': 100.0}, **kw)
    with pytest.raises(ParameterError):
        mv.StepSequence(3, **args)


@pytest.mark.parametrize('knots', [8, 22])
def test_slow_yaw_mode_of_the_ship_is_the_slowest_eigenvalue(model, knots):
    """r left to itself at zero rudder decays, once the fast mode has gone, as exp(sigma t) with
    sigma the slower eigenvalue of the linearised sway-yaw dynamics: about 6.2 Nomoto times T."""
    x = model.initial_state({'u': knots * KN})
    cmd, env = model.default_command(), Environment({})
    jac = np.zeros((2, 2))
    for j, i in enumerate((7, 11)):
        xp, xm = x.copy(), x.copy()
        xp[i] += 1e-6
        xm[i] -= 1e-6
        jac[:, j] = (model.derivatives(0.0, xp, cmd, env)[[7, 11]]
                     - model.derivatives(0.0, xm, cmd, env)[[7, 11]]) / 2e-6
    sigma = max(np.linalg.eigvals(jac).real)
    T = 3.58 * model.L / (knots * KN)
    s = mv.run(model, env, mv.Spiral([0.0], hold=1e6), {'u': knots * KN, 'r': 0.002}, 4.0 * T,
               control_rate=2.0)
    t, r = s['/ship/state']['t'], s['/ship/state']['yaw_rate']
    r2, r4 = np.interp([2.0 * T, 4.0 * T], t, r)
    assert math.log(r4 / r2) / (2.0 * T) == pytest.approx(sigma, rel=0.02)
    assert -1.0 / sigma / T == pytest.approx(6.2, abs=0.2)


def spiral_scenario(steps, hold, rate=0.0, window=0.0):
    return {'vessel': 'ship', 'control_rate': 2.0, 'nodes': [
        {'package': 'vessel_sim', 'executable': 'manoeuvre', 'parameters': {
            'manoeuvre': 'spiral', 'rudder_steps': steps, 'hold': hold, 'settle_rate': rate,
            'settle_window': window, 'execute_time': 0.0, 'rate': 2.0}}]}


def test_zero_rudder_step_settles_near_zero_and_a_fixed_hold_leaves_a_false_loop(model):
    """22 kn: at 0 deg the symmetric ship's steady yaw rate is 0. A settled 0 deg step ends
    within the criterion's tolerance eps = 0.005 U/L of it; the old fixed 280 s steps end with r
    still at a large fraction of the yaw rate of the step before (the apparent loop)."""
    U = 22 * KN
    T = 3.58 * model.L / U
    eps = math.degrees(0.005 * U / model.L)
    rate, window = eps / (6.2 * T), 1.5 * T
    env = Environment({})
    steps = [2.0, 0.0, 5.0]
    settled_run = mv.run(model, env, mv.Spiral(steps, 30 * T, settle_rate=rate,
                                               settle_window=window), {'u': U}, 36 * T,
                         control_rate=2.0)
    m = ms.spiral(settled_run, spiral_scenario(steps, 30 * T, rate, window))
    assert m['rudder_deg'] == steps and m['settled'][:2] == [True, True]
    assert 0.0 < m['steady_yaw_rate_deg_s'][1] < eps
    assert max(m['step_duration_s'][:2]) < 30 * T        # each moved on early, once settled
    fixed_run = mv.run(model, env, mv.Spiral([2.0, 0.0], 280.0), {'u': U}, 560.0,
                       control_rate=2.0)
    m = ms.spiral(fixed_run, spiral_scenario([2.0, 0.0], 280.0, rate, window))
    assert m['settled'] == [False, False]
    r2, r0 = m['steady_yaw_rate_deg_s']
    assert r0 > 5 * eps and r0 > 0.25 * r2


def test_reverse_spiral_metrics_replay_the_manoeuvres_own_steps(model):
    U = 22 * KN
    T = 3.58 * model.L / U
    rate, window = 0.005 / (6.2 * T), 1.5 * T
    man = mv.ReverseSpiral([0.1, 0.0, -0.1], 30 * T, settle_rate=rate, settle_window=window)
    s = mv.run(model, Environment({}), man, {'u': U}, 40 * T, control_rate=2.0)
    scenario = {'vessel': 'ship', 'control_rate': 2.0, 'nodes': [
        {'executable': 'manoeuvre', 'parameters': {
            'manoeuvre': 'reverse_spiral', 'rate_steps': [0.1, 0.0, -0.1], 'hold': 30 * T,
            'settle_rate': rate, 'settle_window': window, 'execute_time': 0.0, 'rate': 2.0}}]}
    m = ms.reverse_spiral(s, scenario)
    online = [end - start for start, end, _ in man.sequence.finished]
    # the same step boundaries (the first step counts its last tick: the order computed then)
    assert m['step_duration_s'][:2] == pytest.approx(online, abs=0.5)
    assert m['settled'] == [True, True, True]
    assert m['steady_yaw_rate_deg_s'] == pytest.approx([0.1, 0.0, -0.1], abs=1e-3)
    # a stable ship: starboard rudder for a starboard turn, the same on both sides
    assert m['mean_rudder_deg'][0] > 0.0 > m['mean_rudder_deg'][2]
    assert m['mean_rudder_deg'][0] == pytest.approx(-m['mean_rudder_deg'][2], rel=0.02)
    assert m['rudder_slope_at_zero_deg_per_deg_s'] > 0.0
