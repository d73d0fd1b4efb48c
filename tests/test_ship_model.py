"""Container ship model: design point, course stability, symmetry, wind, current, stopping,
sign convention at the ROS interface, parameter errors."""
import math

import numpy as np
import pytest

from vessel_sim.config import load_vessel_config
from vessel_sim.environment.world import Environment
from vessel_sim import manoeuvres as mv
from vessel_sim.metrics import ship as ms
from vessel_sim.models.base import rk4_step
from vessel_sim.parameters import ParameterError
from vessel_sim.models.ship import ShipModel

KN = 1852.0 / 3600.0
HP = 735.49875          # metric horsepower, as in the report


def params(**over):
    p = load_vessel_config('ship')['model']
    p.update(over)
    return p


@pytest.fixture(scope='module')
def model():
    return ShipModel(params())


def test_design_point_at_22_knots(model):
    """Report: 32,450 DHP at 110 RPM at the propeller; 22 kn is the top simulated speed."""
    omega, steam = model.steady_state(22 * KN)
    x = model.initial_state({'u': 22 * KN})
    power = model.loads(0.0, x, Environment({}))['delivered_power']
    assert omega * 60 / (2 * math.pi) == pytest.approx(110.0, rel=0.02)
    assert power / HP == pytest.approx(32450.0, rel=0.05)
    assert 0.9 < steam <= 1.0


@pytest.mark.parametrize('knots', [8, 12, 22])
def test_course_stable(model, knots):
    """Linearised sway-yaw dynamics about the straight run: both eigenvalues stable."""
    x = model.initial_state({'u': knots * KN})
    cmd = model.initial_command(x)
    env = Environment({})
    f0 = model.derivatives(0.0, x, cmd, env)
    jac = np.zeros((2, 2))
    for j, i in enumerate((7, 11)):
        xp = x.copy()
        xp[i] += 1e-6
        jac[:, j] = (model.derivatives(0.0, xp, cmd, env)[[7, 11]] - f0[[7, 11]]) / 1e-6
    assert np.all(np.linalg.eigvals(jac).real < 0.0)


def test_port_and_starboard_turns_mirror(model):
    env = Environment({})
    runs = [mv.run(model, env, mv.TurningCircle(35.0, side), {'u': 12 * KN}, 400.0)
            ['/ship/state'] for side in ('port', 'starboard')]
    p, s = runs
    assert np.abs(p['east']).max() > 300.0
    np.testing.assert_allclose(p['north'], s['north'], atol=1e-6)
    np.testing.assert_allclose(p['east'], -s['east'], atol=1e-6)
    np.testing.assert_allclose(p['yaw_rate'], -s['yaw_rate'], atol=1e-12)


def test_rudder_sign_at_the_ros_interface(model):
    """ROS: positive rudder turns the bow to starboard; the published angle keeps that sign."""
    x = model.initial_state({'u': 12 * KN})
    cmd = {'rudder': np.array([math.radians(20.0)]), 'engine_order': np.array([x[14]])}
    env = Environment({})
    for k in range(1200):
        x = rk4_step(model, k * 0.05, x, cmd, env, 0.05)
    assert x[11] > 0.0 and 0.0 < x[5] < math.pi
    assert x[12] < 0.0      # internal report sign: to starboard is negative
    assert model.actuator_state(1200 * 0.05, x, cmd, env)['surfaces']['rudder'] == pytest.approx(
        math.radians(20.0), abs=math.radians(0.5))


def test_uniform_current_carries_the_ship(model):
    """Starting with the water's motion (over-ground v = current), the track is the calm one
    plus the current times t. Air density ~0 removes the (correct) current-wind coupling."""
    still_air = {'air_density': 1e-9}
    calm = mv.run(model, Environment(still_air), mv.TurningCircle(20.0, 'port'),
                  {'u': 12 * KN}, 300.0)['/ship/state']
    env = Environment(dict(still_air, current={'speed': 1.0, 'direction': math.pi / 2}))
    drift = mv.run(model, env, mv.TurningCircle(20.0, 'port'),
                   {'u': 12 * KN, 'v': 1.0}, 300.0)['/ship/state']
    t = drift['t']
    np.testing.assert_allclose(drift['east'] - calm['east'], 1.0 * t, atol=1e-6)
    np.testing.assert_allclose(drift['north'], calm['north'], atol=1e-6)
    np.testing.assert_allclose(drift['heading'], calm['heading'], atol=1e-9)


def wind_turn(model, wind_from, duration=2700.0):
    """35 deg port turn at 8 kn, true wind 12 m/s from `wind_from` (rad, initial course 0)."""
    env = Environment({'wind': {'speed': 12.0, 'direction': wind_from}} if wind_from is not None
                      else {})
    return mv.run(model, env, mv.TurningCircle(35.0, 'port'), {'u': 8 * KN}, duration)


def loop_centres(state):
    psi = np.unwrap(state['heading'])
    turns = np.floor(-(psi - psi[0]) / (2 * math.pi))
    return [ms.fit_circle(state['north'][turns == k], state['east'][turns == k])[:2]
            for k in (1, 2)]


@pytest.mark.parametrize('wind_from,sign', [(1.5 * math.pi, 1.0), (0.5 * math.pi, -1.0)])
def test_beam_wind_drifts_the_turning_circle_downwind(model, wind_from, sign):
    """The report's section 4.2 case IV (wind on the port beam, from the west) and its mirror: the
    loop centres move downwind by a good fraction of the loop."""
    s = wind_turn(model, wind_from)['/ship/state']
    (n1, e1), (n2, e2) = loop_centres(s)
    assert sign * (e2 - e1) > 50.0


def test_head_and_following_wind_change_the_speed(model):
    """Cases II/III: with the engine trimmed for 8 kn in calm air, a head wind slows the ship
    in the first minute of the turn and a following wind (12 m/s > 8 kn) pushes it."""
    speed = {}
    for name, frm in (('none', None), ('head', 0.0), ('astern', math.pi)):
        st = wind_turn(model, frm, duration=60.0)['/ship/state']
        speed[name] = float(np.mean(st['surge']))
    assert speed['head'] < speed['none'] - 0.01
    assert speed['astern'] > speed['none'] + 0.01


def test_crash_stop_and_low_speed_stay_finite(model):
    s = mv.run(model, Environment({}), mv.CrashStop(), {'u': 22 * KN}, 900.0)
    st = s['/ship/state']
    for k in ('north', 'east', 'surge', 'sway', 'yaw_rate'):
        assert np.all(np.isfinite(st[k]))
    assert st['surge'].min() < 0.0               # through zero speed and astern
    assert np.abs(st['yaw_rate']).max() < 1e-6   # rudder amidships, no side force
    # hard-over rudder from rest with the engine stopped
    x = model.initial_state({})
    cmd = {'rudder': np.array([math.radians(35.0)]), 'engine_order': np.array([0.0])}
    for k in range(2000):
        x = rk4_step(model, k * 0.05, x, cmd, Environment({'wind': {'speed': 20.0}}), 0.05)
    assert np.all(np.isfinite(x))


@pytest.mark.parametrize('key,value', [
    ('length', -210.0), ('B3', 'minus 220'), ('A2', 0.01), ('steering_band', 0.0),
    ('m_minus_B1', -10.0), ('propeller_pitch_ratio', 3.0), ('water_density', float('nan')),
])
def test_invalid_parameters(key, value):
    with pytest.raises(ParameterError) as e:
        ShipModel(params(**{key: value}))
    assert e.value.name == key


def test_missing_parameter_and_unreachable_speed(model):
    p = params()
    del p['C7']
    with pytest.raises(ParameterError):
        ShipModel(p)
    with pytest.raises(ParameterError):
        model.steady_state(30 * KN)


def test_the_engine_holds_its_initial_steam_until_an_order_arrives_and_the_model_is_unchanged(
        model):
    fields = dict(model.command_fields)
    x = model.initial_state({'u': 12 * KN})
    assert 0.0 < x[14] < 1.0
    assert model.command_fields == fields and model.default_command()['engine_order'][0] == 0.0
    cmd = model.initial_command(x)
    assert cmd['engine_order'][0] == x[14] and cmd['rudder'][0] == 0.0
