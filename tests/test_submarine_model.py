"""Submarine plant: linearisation against the thesis's closed-form design model, asymmetry,
ballast, surfaces, propulsion, bad parameters."""
import math

import numpy as np
import pytest

from vessel_sim.config import load_vessel_config
from vessel_sim.environment.world import Environment
from vessel_sim.models.base import rk4_step
from vessel_sim.parameters import ParameterError
from vessel_sim.models.submarine import SubmarineModel
from vessel_control.laws.heave_pitch_model import heave_pitch_model

from submarine_closed_loop import FT, LB, params

STATES = [2, 8, 4, 10]      # down, w, pitch, q
PLANES = [12, 13]           # stern, fairwater (actual angles)


def jacobian(model, x0, cmd, columns, h=1e-6):
    env = Environment({})
    J = np.zeros((4, len(columns)))
    for j, i in enumerate(columns):
        xp, xm = x0.copy(), x0.copy()
        xp[i] += h
        xm[i] -= h
        J[:, j] = (model.derivatives(0.0, xp, cmd, env)[STATES]
                   - model.derivatives(0.0, xm, cmd, env)[STATES]) / (2 * h)
    return J


@pytest.mark.parametrize('speed_kn', [8.0, 15.0, 20.0])
def test_finite_difference_linearisation_equals_section5_model(speed_kn):
    p = params()
    model = SubmarineModel(p)
    U = speed_kn * 1852.0 / 3600.0
    x0 = model.initial_state({'down': 100.0, 'u': U})
    cmd = model.default_command()
    cmd['speed'][:] = U
    A = jacobian(model, x0, cmd, STATES)
    B = jacobian(model, x0, cmd, PLANES)
    design = heave_pitch_model(p, U, full=True, zq_term='corrected')
    np.testing.assert_allclose(A, design.A, rtol=1e-6, atol=1e-8)
    np.testing.assert_allclose(B, design.B, rtol=1e-6, atol=1e-10)
    # the thesis's reduced model is the same with the theta column removed
    reduced = heave_pitch_model(p, U, full=False, zq_term='corrected').A
    A_no_theta = A.copy()
    A_no_theta[:, 2] = 0.0
    np.testing.assert_allclose(A_no_theta, reduced, rtol=1e-6, atol=1e-8)
    # and the printed Z'q-only variant differs exactly by U m' in A21
    thesis = heave_pitch_model(p, U, full=False, zq_term='thesis').A
    assert thesis[1, 3] != pytest.approx(reduced[1, 3], rel=1e-3)


def test_zero_planes_boat_is_light_and_pitches_up():
    p = params()
    model = SubmarineModel(p)
    env = Environment({})
    x = model.initial_state({'down': 500 * FT})
    cmd = model.default_command()
    # the level, zero-plane boat is pushed up (light) with a bow-up moment
    xdot = model.derivatives(0.0, x, cmd, env)
    assert xdot[8] < 0.0 and xdot[10] > 0.0
    for _ in range(int(120 / model.default_dt)):
        x = rk4_step(model, 0.0, x, cmd, env, model.default_dt)
    assert math.degrees(x[4]) > 1.0            # settles bow up ...
    assert x[2] < 500 * FT - 50 * FT           # ... and rises


def test_trim_ballast_cancels_the_asymmetry():
    model = SubmarineModel(params())
    env = Environment({})
    tanks = model.trim_ballast()
    assert tanks[0] > 0.0 and tanks[1] == pytest.approx(-tanks[2])
    x = model.initial_state({'down': 500 * FT, 'tank_auxiliary': tanks[0],
                             'tank_forward_trim': tanks[1], 'tank_after_trim': tanks[2]})
    xdot = model.derivatives(0.0, x, model.default_command(), env)
    assert abs(xdot[8]) < 1e-9 and abs(xdot[10]) < 1e-12


@pytest.mark.parametrize('lineup,signs', [(1, (-1, 0, 0)), (2, (1, 0, 0)), (3, (0, -1, 1)),
                                          (4, (0, 1, -1)), (0, (0, 0, 0))])
def test_pump_lineups_move_water_and_conserve_it_in_transfers(lineup, signs):
    model = SubmarineModel(params())
    env = Environment({})
    x = model.initial_state({'down': 500 * FT})
    cmd = model.default_command()
    cmd['pump_lineup'][:] = lineup
    start = x[15:18].copy()
    for _ in range(int(60 / model.default_dt)):
        x = rk4_step(model, 0.0, x, cmd, env, model.default_dt)
    moved = (x[15:18] - start) / LB
    np.testing.assert_allclose(moved, np.array(signs) * 3860.0, rtol=1e-9, atol=1e-6)
    if lineup in (3, 4):
        assert abs(np.sum(x[15:18] - start)) < 1e-9      # trim transfers conserve water
    state = model.actuator_state(0.0, x, cmd, env)
    assert state['pump_lineup'] == lineup
    assert state['tank_names'] == ['auxiliary', 'forward_trim', 'after_trim']


def test_flooding_the_auxiliary_tank_at_speed_gives_an_up_angle_and_a_rise():
    # Thesis L649-653 (S2): with fixed planes the flooded boat "assumed an up angle" and rose: the
    # sinking velocity's Munk moment (M'w > 0) pitches the bow up above the critical speed.
    model = SubmarineModel(params())
    env = Environment({})
    tanks = model.trim_ballast() + np.array([20000 * LB, 0.0, 0.0])
    x = model.initial_state({'down': 500 * FT, 'tank_auxiliary': tanks[0],
                             'tank_forward_trim': tanks[1], 'tank_after_trim': tanks[2]})
    for _ in range(int(60 / model.default_dt)):
        x = rk4_step(model, 0.0, x, model.default_command(), env, model.default_dt)
    assert x[4] > math.radians(0.5)
    assert x[2] < 500 * FT - 5 * FT


def test_surfaces_follow_orders_within_rate_and_position_limits():
    model = SubmarineModel(params())
    env = Environment({})
    x = model.initial_state({'down': 500 * FT})
    cmd = model.default_command()
    cmd['stern_planes'][:] = math.radians(90.0)   # beyond the 25 deg limit
    cmd['rudder'][:] = math.radians(10.0)
    dt = model.default_dt
    x = rk4_step(model, 0.0, x, cmd, env, 1.0)
    assert math.degrees(x[12]) == pytest.approx(5.0, abs=1e-6)       # 5 deg/s rate limit
    for _ in range(int(20 / dt)):
        x = rk4_step(model, 0.0, x, cmd, env, dt)
    assert math.degrees(x[12]) == pytest.approx(25.0, abs=1e-3)
    # positive (ROS) rudder turns the bow to starboard: heading increases
    assert x[11] > 0.0
    assert model.actuator_state(0.0, x, cmd, env)['surfaces']['rudder'] == pytest.approx(x[14])


def test_speed_settles_near_the_commanded_speed():
    model = SubmarineModel(params())
    env = Environment({})
    x = model.initial_state({'down': 500 * FT, 'u': 3.0})
    cmd = model.default_command()
    for _ in range(int(300 / model.default_dt)):
        x = rk4_step(model, 0.0, x, cmd, env, model.default_dt)
    assert x[6] == pytest.approx(model.design_speed, rel=0.01)


@pytest.mark.parametrize('key,value', [
    ('model.length', -3.0), ('model.m_prime', 0.0), ('model.coefficients.Zw', float('nan')),
    ('model.coefficients.Zwdot', 0.5), ('model.coefficients.Zbogus', 1.0),
    ('model.tank_x_prime', [0.0, 0.4]), ('model.stern_planes.rate', 0.0),
    ('model.propulsion.breakpoints', [2.0, 1.0, 3.0]), ('model.pump_rate', -1.0)])
def test_invalid_parameter_raises_parameter_error(key, value):
    with pytest.raises(ParameterError) as info:      # from the file's schema, or the model
        SubmarineModel(load_vessel_config('submarine', overrides={key: value})['model'])
    assert key.split('.')[-1] in str(info.value)
