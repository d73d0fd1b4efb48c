"""Inspection ROV model (vessel_sim/models/rov.py) against docs/rov.md: drag balance per
direction, the thrust configuration matrix against the seed's distribution table, passive
roll/pitch, thruster limits, dead band and lag, current handling, parameter errors."""
import math
import os

import numpy as np
import pytest

from vessel_sim.config import load_vessel_config
from vessel_sim.environment.world import Environment
from vessel_sim.registry import model_class
from vessel_sim.models.base import ParameterError, rk4_step
from vessel_sim.models.products import kinematics
from vessel_sim.models.rov import RovModel
from vessel_sim.models.thrusters import ThrusterSet

PARAMS = os.path.join(os.path.dirname(__file__), '..', 'ros_ws', 'src', 'vessel_sim', 'params',
                      'rov.yaml')


def rov_params(**changes):
    params = load_vessel_config('rov', path=PARAMS)['model']
    params.update(changes)
    return params


def still_water():
    return Environment({'seabed_depth': 15})


def run(model, env, x, thrusters, duration, dt=0.01, hold=False):
    """Integrate with a constant thrust demand; hold=True clamps the vehicle (bollard rig)."""
    cmd = {'thrusters': np.asarray(thrusters, dtype=float)}
    t = 0.0
    for _ in range(int(round(duration / dt))):
        x = rk4_step(model, t, x, cmd, env, dt)
        t += dt
        if hold:
            x[0:12] = 0.0
    return x, cmd


def steady_speed(b_pos, c_pos, b_neg, c_neg, force):
    """Root of b x + c x|x| = F with the coefficients of the direction F pushes towards."""
    b, c = (b_pos, c_pos) if force >= 0.0 else (b_neg, c_neg)
    x = (-b + math.sqrt(b * b + 4.0 * c * abs(force))) / (2.0 * c)
    return math.copysign(x, force)


# (case, thrust demands F1..F4, index in nu, row of tau, drag key prefix, pos/neg direction names)
DRAG_CASES = [
    ('forward', [20, 20, 0, 0], 0, 0, 'surge', 'forward', 'backward'),
    ('backward', [-15, -15, 0, 0], 0, 0, 'surge', 'forward', 'backward'),
    ('right', [0, 0, -20, 20], 1, 1, 'sway', 'starboard', 'port'),
    ('left', [0, 0, 20, -20], 1, 1, 'sway', 'starboard', 'port'),
    ('down', [0, 0, 15, 15], 2, 2, 'heave', 'down', 'up'),
    ('up', [0, 0, -15, -15], 2, 2, 'heave', 'down', 'up'),
    ('yaw_starboard', [10, -10, 0, 0], 5, 3, 'yaw', 'starboard', 'port'),
    ('yaw_port', [-10, 10, 0, 0], 5, 3, 'yaw', 'starboard', 'port'),
]


@pytest.mark.parametrize('case,demand,axis,row,name,pos,neg', DRAG_CASES,
                         ids=[c[0] for c in DRAG_CASES])
def test_constant_thrust_gives_drag_balance_speed(case, demand, axis, row, name, pos, neg):
    # No net buoyancy and the drag centre at the CG, so the axis is not disturbed by tilt; the
    # identified frame drag alone (no tether, tests/test_rov_tether.py).
    params = rov_params(net_buoyancy=0.0, drag_centre_height=0.0, tether_length=0.0)
    model = RovModel(params)
    x, cmd = run(model, still_water(), model.initial_state({'down': 5.0}), demand, 40.0)
    produced = np.array(model.actuator_state(x, cmd)['thruster_thrust'])
    force = float(model.configuration[row] @ produced)
    coeffs = [params[f'drag_{name}_{d}_{k}'] for d in (pos, neg) for k in ('linear', 'quadratic')]
    expected = steady_speed(*coeffs, force)
    assert abs(force) > 5.0
    assert x[6 + axis] == pytest.approx(expected, rel=1e-5)


def test_drag_balance_holds_for_velocity_relative_to_the_water():
    params = rov_params(net_buoyancy=0.0, drag_centre_height=0.0, tether_length=0.0)
    model = RovModel(params)
    env = Environment({'current': {'speed': 0.2, 'direction': 0.0}, 'seabed_depth': 15})
    x, cmd = run(model, env, model.initial_state({'down': 5.0}), [20, 20, 0, 0], 40.0)
    force = float(model.configuration[0] @ model.actuator_state(x, cmd)['thruster_thrust'])
    relative = steady_speed(params['drag_surge_forward_linear'],
                            params['drag_surge_forward_quadratic'],
                            params['drag_surge_backward_linear'],
                            params['drag_surge_backward_quadratic'], force)
    assert x[6] == pytest.approx(relative + 0.2, rel=1e-5)


def test_vehicle_without_thrust_drifts_with_the_current_at_any_heading():
    model = RovModel(rov_params(tether_length=0.0))     # a tether would hold it back
    env = Environment({'current': {'speed': 0.3, 'direction': math.pi / 2}, 'seabed_depth': 15})
    x0 = model.initial_state({'down': 5.0, 'heading': math.radians(30.0), 'r': 0.2})
    x, cmd = run(model, env, x0, [0, 0, 0, 0], 150.0)
    velocity_ned = kinematics(x[0:6], x[6:12])[0:3]
    assert velocity_ned[0:2] == pytest.approx([0.0, 0.3], abs=2e-3)
    truth = model.truth(150.0, x, cmd, env)
    assert np.linalg.norm(truth.water_velocity[0:2]) < 2e-3


def test_position_and_attitude_rates_are_the_6dof_kinematics():
    model = RovModel(rov_params())
    x = model.initial_state({'down': 3.0, 'roll': 0.1, 'pitch': -0.2, 'heading': 2.0, 'u': 0.4,
                             'v': -0.1, 'w': 0.05, 'p': 0.02, 'q': -0.03, 'r': 0.1})
    xdot = model.derivatives(0.0, x, model.default_command(), still_water())
    assert xdot[0:6] == pytest.approx(kinematics(x[0:6], x[6:12]), abs=1e-12)


def rov_thrusters(L3, L4, e, params):
    """The ROV's four thrusters on arms L3, L4 and inclined by e, written out as the parameter
    file does (docs/rov.md#layout-and-configuration-matrix), with its limits and shaft model."""
    c, s = math.cos(e), math.sin(e)
    given = params['thrusters'][0]
    rows = [('F1', [0.0, -L3, 0.0], [1.0, 0.0, 0.0]), ('F2', [0.0, L4, 0.0], [1.0, 0.0, 0.0]),
            ('F3', [0.0, -L3 * c, L3 * s], [0.0, -c, s]),
            ('F4', [0.0, L4 * c, L4 * s], [0.0, c, s])]
    return [{'name': name, 'position': position, 'direction': direction,
             'thrust_min': given['thrust_min'], 'thrust_max': given['thrust_max'],
             'dynamics': dict(given['dynamics'])} for name, position, direction in rows]


def distribution_table(F, L3, L4, e):
    """Thruster shares for a unit demand of each DOF (the seed's table,
    docs/rov.md#layout-and-configuration-matrix)."""
    return {
        0: [F * L4 / (L3 + L4), F * L3 / (L3 + L4), 0.0, 0.0],          # surge F
        3: [F / (L3 + L4), -F / (L3 + L4), 0.0, 0.0],                   # yaw M
        1: [0.0, 0.0, -0.5 * F / math.cos(e), 0.5 * F / math.cos(e)],   # sway F
        2: [0.0, 0.0, 0.5 * F / math.sin(e), 0.5 * F / math.sin(e)],    # heave F
    }


@pytest.mark.parametrize('L3,L4,e', [(0.30, 0.30, math.radians(45.0)),
                                     (0.22, 0.35, math.radians(38.0))])
def test_inverse_configuration_matrix_is_the_seed_distribution_table(L3, L4, e):
    params = rov_params()
    model = RovModel(rov_params(thrusters=rov_thrusters(L3, L4, e, params)))
    T_inv = np.linalg.inv(model.configuration)
    for row, shares in distribution_table(7.0, L3, L4, e).items():
        tau = np.zeros(4)
        tau[row] = 7.0
        assert T_inv @ tau == pytest.approx(shares, abs=1e-12)


def test_model_and_parameter_file_share_one_configuration():
    params = rov_params()
    thrusters = ThrusterSet(params['thrusters'])
    model = RovModel(params)
    assert thrusters.rows == (0, 1, 2, 5)        # X, Y, Z, N: no roll or pitch moment
    assert np.array_equal(thrusters.configuration, model.configuration)
    assert np.array_equal(thrusters.thrust_min, model.thrust_min)
    assert np.array_equal(thrusters.thrust_max, model.thrust_max)
    assert model.thruster_names == ['F1_port_horizontal', 'F2_starboard_horizontal',
                                    'F3_port_inclined', 'F4_starboard_inclined']
    # the parameter file's layout is the docs' choice L3 = L4 = 0.30 m, e = 45 deg
    # (docs/rov.md#choices-where-the-source-is-lost)
    chosen = RovModel(rov_params(thrusters=rov_thrusters(0.30, 0.30, math.radians(45.0), params)))
    assert model.configuration == pytest.approx(chosen.configuration, abs=1e-15)
    # 100 N ahead, less astern (docs/rov.md#thrust-and-limits)
    assert np.all(model.thrust_max == 100.0) and np.all(model.thrust_min == -70.0)


def test_positive_thrust_directions_in_frd():
    model = RovModel(rov_params())
    T = model.configuration
    assert T[:, 0][0] > 0 and T[:, 0][3] > 0    # F1 (port) ahead: forward, bow to starboard
    assert T[:, 1][0] > 0 and T[:, 1][3] < 0    # F2 (starboard) ahead: forward, bow to port
    assert T[:, 2][1] < 0 and T[:, 2][2] > 0    # F3 (port inclined): to port and down
    assert T[:, 3][1] > 0 and T[:, 3][2] > 0    # F4 (starboard inclined): to starboard and down


def test_roll_and_pitch_return_to_level_after_a_disturbance():
    model = RovModel(rov_params())
    x0 = model.initial_state({'down': 5.0, 'roll': math.radians(12.0),
                              'pitch': math.radians(-9.0)})
    x, _ = run(model, still_water(), x0, [0, 0, 3, 3], 30.0)
    assert abs(x[3]) < math.radians(0.1) and abs(x[4]) < math.radians(0.1)


@pytest.mark.parametrize('demand,angle,row', [([0, 0, -30, 30], 3, 1), ([25, 25, 0, 0], 4, 0)],
                         ids=['sway_heels', 'surge_trims'])
def test_drag_above_the_cg_tilts_the_moving_vehicle(demand, angle, row):
    # At steady speed the drag (= -thrust) acts drag_centre_height above the CG and the
    # buoyancy couple W BG sin(angle) balances it (the water drags the top back while the
    # thrusters push at CG height): roll = asin(-h Y / (W BG)), pitch = asin(h X / (W BG)).
    params = rov_params(net_buoyancy=0.0, tether_length=0.0)    # the frame's drag = -thrust
    model = RovModel(params)
    x, cmd = run(model, still_water(), model.initial_state({'down': 5.0}), demand, 40.0)
    tau = model.configuration @ np.array(model.actuator_state(x, cmd)['thruster_thrust'])
    couple = params['mass_in_air'] * 9.80665 * params['buoyancy_centre_height']
    h = params['drag_centre_height']
    sign = -1.0 if angle == 3 else 1.0
    expected = math.asin(sign * h * tau[row] / couple)
    assert abs(expected) > math.radians(1.0)
    assert x[angle] == pytest.approx(expected, rel=1e-3)


def test_buoyancy_above_weight_makes_the_idle_vehicle_rise():
    model = RovModel(rov_params())
    x, _ = run(model, still_water(), model.initial_state({'down': 5.0}), [0, 0, 0, 0], 20.0)
    assert x[2] < 5.0 and x[8] < 0.0


def bollard(model, demand, duration=3.0):
    """Vehicle held still: produced thrust and saturation flags after `duration`."""
    x, cmd = run(model, still_water(), model.initial_state({}), demand, duration, hold=True)
    state = model.actuator_state(x, cmd)
    return np.array(state['thruster_thrust']), state['thruster_saturated'], x[12:16]


def test_thrust_limits_forward_and_astern():
    model = RovModel(rov_params())
    thrust, saturated, _ = bollard(model, [500.0, -500.0, 60.0, -60.0])
    assert thrust == pytest.approx([100.0, -70.0, 60.0, -60.0], rel=1e-3)
    assert saturated == [True, True, False, False]


def test_dead_band_near_zero():
    model = RovModel(rov_params())
    thrust, saturated, omega = bollard(model, [0.5, -0.9, 2.0, -2.0])
    assert thrust[0:2] == pytest.approx([0.0, 0.0], abs=1e-12)
    assert omega[0:2] == pytest.approx([0.0, 0.0], abs=1e-12)
    assert thrust[2:4] == pytest.approx([2.0, -2.0], rel=1e-3)
    assert saturated == [False] * 4


def test_shaft_lag_delays_thrust():
    model = RovModel(rov_params())
    cmd = {'thrusters': np.array([50.0, 50.0, 50.0, 50.0])}
    x, env, t, history = model.initial_state({}), still_water(), 0.0, []
    for _ in range(200):
        x = rk4_step(model, t, x, cmd, env, 0.01)
        x[0:12] = 0.0
        t += 0.01
        history.append(model.actuator_state(x, cmd)['thruster_thrust'][0])
    history = np.array(history)
    assert history[1] < 0.2 * 50.0                # 20 ms after the step: far from the demand
    assert np.all(np.diff(history) >= -1e-9)      # rises without overshoot
    assert history[-1] == pytest.approx(50.0, rel=1e-3)
    t63 = 0.01 * (1 + np.argmax(history >= 0.632 * 50.0))
    assert 0.05 < t63 < 1.0                       # a lag of tenths of a second


@pytest.mark.parametrize('key,value', [('mass_in_air', -80.0), ('inertia_sway', -1.0),
                                       ('drag_heave_up_quadratic', -5.0),
                                       ('tether_length', -1.0), ('tether_diameter', 0.0),
                                       ('tether_drag_coefficient', -0.5)])
def test_invalid_parameter_names_itself(key, value):
    with pytest.raises(ParameterError) as err:
        RovModel(rov_params(**{key: value}))
    assert err.value.name == key and key in str(err.value)


@pytest.mark.parametrize('index,key,value,allowed', [
    (0, 'thrust_max', 0.0, '> 0.0'), (3, 'dynamics.motor_kv', -33.0, '> 0.0'),
    (1, 'dynamics.dead_band', 150.0, '[0.0, 100.0]'),          # within the thruster's limit
    (2, 'dynamics.reverse_thrust_ratio', 1.5, '(0.0, 1.0]')])
def test_invalid_thruster_parameter_names_itself(index, key, value, allowed):
    params = rov_params()
    entry = params['thrusters'][index]
    if '.' in key:
        entry['dynamics'][key.split('.')[1]] = value
    else:
        entry[key] = value
    with pytest.raises(ParameterError) as err:
        RovModel(params)
    assert err.value.name == f'thrusters.{index}.{key}' and allowed in str(err.value)


def test_missing_parameter_names_itself():
    params = rov_params()
    del params['tether_length']
    with pytest.raises(ParameterError, match='tether_length'):
        RovModel(params)
    params = rov_params()
    del params['thrusters'][2]['dynamics']['motor_kq']
    with pytest.raises(ParameterError, match=r"'thrusters\.2\.dynamics\.motor_kq'"):
        RovModel(params)


def test_a_misspelt_shaft_constant_names_itself():
    params = rov_params()
    params['thrusters'][1]['dynamics']['motor_kw'] = 33.0
    with pytest.raises(ParameterError, match=r"'thrusters\.1\.dynamics\.motor_kw'.*motor_kv"):
        RovModel(params)


def test_the_model_refuses_a_set_it_cannot_integrate():
    params = rov_params()
    with pytest.raises(ParameterError, match='four thrusters'):
        RovModel(rov_params(thrusters=params['thrusters'][:3]))
    # F1 moved 0.1 m below the CG: its thrust pitches the bow up, a moment the model lacks
    params['thrusters'][0]['position'] = [0.0, -0.30, 0.1]
    with pytest.raises(ParameterError, match='no roll or pitch moment') as err:
        RovModel(params)
    assert err.value.name == 'thrusters'


def test_registered_under_rov():
    assert model_class('rov') is RovModel
    assert RovModel.default_dt == 0.01
    assert RovModel.command_fields['thrusters'].size == 4
