"""Hydrofoil plant (Nagara 1974): linear coefficients, trim, waves, broaching, bad parameters."""
import math

import numpy as np
import pytest

from hydrofoil_loop import build
from vessel_sim.config import load_vessel_config
from vessel_sim.registry import model_class
from vessel_sim.parameters import ParameterError
from vessel_sim.models.hydrofoil import FLAPS, HydrofoilModel

FT, LB, DEG = 0.3048, 4.4482216152605, math.pi / 180


@pytest.fixture(scope='module')
def plant():
    model, env, cfg = build()
    return model, env, model.initial_state(cfg['initial'])


def deriv(model, env, x, **flaps):
    cmd = model.default_command()
    for k, v in flaps.items():
        cmd[k][0] = v
    return model.derivatives(0.0, x, cmd, env)


def test_registered_and_initial_state(plant):
    model, _, x = plant
    assert model_class('hydrofoil') is HydrofoilModel
    assert x[2] == pytest.approx(-11.5 * FT) and x[6] == pytest.approx(60.0 * FT)
    assert set(model.command_fields) == set(FLAPS)


def test_linearisation_reproduces_thesis_coefficients(plant):
    """Finite differences of the nonlinear plant at trim against the thesis's linearisation
    (its eqs. 3-9 to 3-24, docs/hydrofoil.md#forces-and-moments; C1..C9, C7 = 0):
    th'' + C1 th' - C2 Z' = C3 dF - C4 dA ;  Z'' + C5 Z' - C6 th' = -C8 dF - C9 dA (ft, deg)."""
    model, env, x = plant

    def d_state(i, h):
        xp, xm = x.copy(), x.copy()
        xp[i] += h
        xm[i] -= h
        return (deriv(model, env, xp) - deriv(model, env, xm)) / (2 * h)

    def d_flap(name, h=1e-4):
        return (deriv(model, env, x, **{name: h}) - deriv(model, env, x, **{name: -h})) / (2 * h)
    dw, dq = d_state(8, 1e-3), d_state(10, 1e-5)
    df, da = d_flap('flap_forward'), d_flap('flap_aft_mid')
    got = {'C1': -dq[10], 'C2': dw[10] * FT, 'C3': df[10] * DEG, 'C4': -da[10] * DEG,
           'C5': -dw[8], 'C6': dq[8] / FT, 'C8': -df[8] * DEG / FT, 'C9': -da[8] * DEG / FT}
    thesis = {'C1': 10.8, 'C2': 0.063, 'C3': 0.083, 'C4': 0.039, 'C5': 7.61, 'C6': 76.3,
              'C8': 1.04, 'C9': 1.215}
    for key, value in thesis.items():
        assert got[key] == pytest.approx(value, rel=0.02), key


def test_trim_at_11_5_ft_and_36_kt(plant):
    model, env, x = plant
    force, moment, depth, lift = model.forces(0.0, x, model.default_command(), env)
    weight = model.mass * env.gravity
    assert depth / FT == pytest.approx([4.0, 5.64, 5.64, 5.64], abs=1e-9)
    # lift (with the drag's vertical component) carries the weight within 0.5 %
    assert abs(force[2]) < 0.005 * weight
    assert lift.sum() == pytest.approx(weight, rel=0.01)
    # lift moments of the forward and aft foils balance (thesis: 3.144e6 vs 3.147e6 ft lb) ...
    fwd = lift[0] * model.foil_points[0, 0]
    aft = -(lift[1:] * model.foil_points[1:, 0]).sum()
    assert fwd == pytest.approx(aft, rel=0.005)
    # ... and the whole residual (thrust, drag) is the weight acting < 0.5 % of the foil base away
    base = model.foil_points[0, 0] - model.foil_points[1, 0]
    assert abs(moment[1]) / weight < 0.005 * base
    assert moment[0] == pytest.approx(0.0, abs=1e-6) and moment[2] == pytest.approx(0.0, abs=1e-6)


def test_flap_limit_acts_on_lift(plant):
    model, env, x = plant
    at_limit = deriv(model, env, x, flap_forward=5 * DEG)
    beyond = deriv(model, env, x, flap_forward=12 * DEG)
    assert beyond == pytest.approx(at_limit, abs=1e-12)
    assert at_limit[8] < deriv(model, env, x, flap_forward=2 * DEG)[8]   # more lift: w' upward


def test_antisymmetric_ailerons_roll_only_and_drag_yaw(plant):
    model, env, x = plant
    d = deriv(model, env, x, flap_aft_port=-2 * DEG, flap_aft_starboard=2 * DEG)
    trim = deriv(model, env, x)
    # more lift to starboard raises the starboard side: roll to port (p' < 0 in FRD)
    assert d[9] < 0.0
    # thesis 5.5: L = -59 919 ft lb per deg of delta_S -> p' = -0.1 rad/s^2 per deg
    assert (d[9] - trim[9]) / 2.0 == pytest.approx(-59919 * LB * FT / model.inertia[0],
                                                    rel=0.02)
    assert d[8] == pytest.approx(trim[8], abs=1e-9)   # no net heave


class UniformWater:
    """A stand-in sea with the same elevation and particle velocity everywhere. The model takes a
    sea as wave components (WaveField.terms): here two of zero frequency and wavenumber, one
    carrying the elevation, the other the velocity (along north and vertical)."""

    def __init__(self, eta, vel_ned):
        self.eta, self.vel = eta, np.asarray(vel_ned, float)
        assert self.vel[1] == 0.0
        speed = math.hypot(self.vel[0], self.vel[2])
        phase = math.atan2(-self.vel[2], self.vel[0])    # up = -v_down = speed sin(phase)
        zero = np.zeros(2)
        self.terms = (np.array([eta, 0.0]), zero, np.array([0.0, phase]), zero,
                      np.array([0.0, speed]), 1.0, 0.0)

    def sample(self, t, north, east, depth):
        n = len(north)
        return np.full(n, self.eta), np.tile(self.vel, (n, 1))

    def elevation(self, t, north, east):
        return self.eta


def with_waves(env, waves):
    env2 = type(env).__new__(type(env))
    env2.__dict__.update(env.__dict__)
    env2.waves = waves
    return env2


def test_orbital_velocity_enters_the_angle_of_attack(plant):
    """Water rising at w0 under a level craft acts as the craft sinking at w0 (relative flow);
    water moving aft at u0 as the craft going u0 faster (dynamic pressure)."""
    model, env, x = plant
    w0, u0 = 0.3, -0.25
    in_sea = deriv(model, with_waves(env, UniformWater(0.0, [u0, 0.0, -w0])), x)
    moved = x.copy()
    moved[6] -= u0
    moved[8] += w0
    calm = deriv(model, env, moved)
    assert in_sea[8] == pytest.approx(calm[8], abs=1e-9)
    assert in_sea[9:12] == pytest.approx(calm[9:12], abs=1e-9)


def test_surface_elevation_enters_submergence(plant):
    model, env, x = plant
    eta = 0.4
    raised = model.forces(0.0, x, model.default_command(),
                          with_waves(env, UniformWater(eta, [0, 0, 0])))
    deeper = x.copy()
    deeper[2] += eta
    calm = model.forces(0.0, deeper, model.default_command(), env)
    assert raised[2] == pytest.approx(calm[2], abs=1e-12)     # submergences
    assert raised[1] == pytest.approx(calm[1], rel=1e-12)     # moments (strut drag uses SE)


def test_broaching_loses_lift_and_is_reported(plant):
    model, env, x = plant
    assert model.events(0.0, x, env) == []
    # a trough 1.5 m deep: the forward foil (1.22 m) leaves the water, the aft ones (1.72 m) not
    trough = with_waves(env, UniformWater(-1.5, [0, 0, 0]))
    force, moment, depth, lift = model.forces(0.0, x, model.default_command(), trough)
    assert lift[0] == 0.0 and np.all(lift[1:] > 0.0)
    events = model.events(0.0, x, trough)
    assert len(events) == 1 and events[0][0] == 1 and events[0][1] == 'broaching'
    assert 'forward' in events[0][2] and 'aft' not in events[0][2]
    # the bow then drops: pitch acceleration nose down, heave acceleration down
    xd = model.derivatives(0.0, x, model.default_command(), trough)
    assert xd[10] < -0.5 and xd[8] > 2.0


def test_strut_submergence_clamped_at_zero(plant):
    model, env, x = plant
    side = x.copy()
    side[7] = 1.0          # sideslip: struts give side force while wetted
    wet = model.forces(0.0, side, model.default_command(), env)[0][1]
    assert wet < 0.0
    flying = side.copy()
    flying[2] = -30.0      # every foil and strut above the water: no hydrodynamic force at all
    f = model.forces(0.0, flying, model.default_command(), env)[0]
    assert f[1] == pytest.approx(0.0, abs=1e-9)
    assert f[2] == pytest.approx(model.mass * env.gravity, rel=1e-12)


def test_flap_servo_option_adds_states():
    cfg = load_vessel_config('hydrofoil')
    model = HydrofoilModel(dict(cfg['model'], flap_time_constant=0.1))
    assert model.extra_state_names == FLAPS and model.state_size == 16
    _, env, _ = build()
    x = model.initial_state(cfg['initial'])
    cmd = model.default_command()
    cmd['flap_forward'][0] = 0.05
    xd = model.derivatives(0.0, x, cmd, env)
    assert xd[12] == pytest.approx(0.5) and np.all(xd[13:16] == 0.0)
    assert model.actuator_state(0.0, x, cmd, env)['flaps']['forward'] == 0.0


@pytest.mark.parametrize('key,value', [('mass', -1.0), ('mass', float('nan')),
                                       ('forward_area', 0.0), ('flap_limit', 0.0),
                                       ('flap_limit', 1.0), ('forward_incidence', 0.5),
                                       ('strut_force_point', 1.5), ('speed', 0.0),
                                       ('flap_time_constant', -0.1)])
def test_invalid_parameters(key, value):
    cfg = load_vessel_config('hydrofoil')
    with pytest.raises(ParameterError) as err:
        HydrofoilModel(dict(cfg['model'], **{key: value}))
    assert err.value.name == key


def test_missing_parameter():
    params = dict(load_vessel_config('hydrofoil')['model'])
    del params['aft_mid_area']
    with pytest.raises(ParameterError):
        HydrofoilModel(params)
