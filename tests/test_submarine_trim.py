"""Automatic trim by model comparison: line-up choice, dead zones, priorities, closed loop."""
import math

import numpy as np
import pytest

from vessel_sim.models.base import ParameterError
from vessel_sim.models.submarine import SubmarineModel
from vessel_control.laws import trim as trimlaw

from submarine_closed_loop import FT, LB, lqr, params, simulate, trim_controller

U15 = 25.33 * FT


def out_of_trim(offsets_lb):
    model = SubmarineModel(params())
    tanks = model.trim_ballast() + np.array(offsets_lb) * LB
    return {'tank_auxiliary': tanks[0], 'tank_forward_trim': tanks[1],
            'tank_after_trim': tanks[2]}


@pytest.mark.parametrize('offsets,expected', [
    ((30000, 0, 0), trimlaw.HEAVY),               # heavy: auxiliary to sea
    ((-30000, 0, 0), trimlaw.LIGHT),              # light: sea to auxiliary
    ((0, 12000, -12000), trimlaw.HEAVY_FORWARD),  # bow heavy: forward to after trim
    ((0, -12000, 12000), trimlaw.LIGHT_FORWARD),  # bow light: after to forward trim
])
def test_advised_lineup_for_each_out_of_trim_case(offsets, expected):
    tc = trim_controller(act=False)       # S15 dead zones (0.08 ft/s, 0.0008 rad/s)
    r = simulate(120.0, autopilot=lqr('drurey1975'), trim=tc, initial=out_of_trim(offsets))
    assert tc.mode == expected
    assert trimlaw.LINEUP_FOR_MODE[expected] == expected
    assert np.all(r['lineup'] == 0)                   # advise only: the pump never ran


def test_in_trim_boat_stays_in_the_dead_zone_and_a_depth_change_starts_no_pump():
    tc = trim_controller(act=True)
    r = simulate(250.0, autopilot=lqr('drurey1975'), trim=tc, initial=out_of_trim((0, 0, 0)),
                 depth_change=20 * FT, change_time=30.0)
    assert abs(r['depth'][-1] / FT - 20.0) < 1.0
    assert np.all(r['lineup'] == 0)
    assert np.abs(r['e_w']).max() < 0.08 * FT and np.abs(r['e_q']).max() < 0.0008
    # a trimmed boat of this hull holds depth with (almost) no plane: the ballast cancels Z*, M*
    late = r['t'] > 240.0
    assert np.abs(np.degrees(r['stern'][late])).max() < 0.05
    assert np.abs(np.degrees(r['fairwater'][late])).max() < 0.05


def static_planes(tanks_kg):
    """(stern, fairwater) [rad] that hold level flight at 15 kn with these tank contents: the
    plane force and moment balance the asymmetry Z*, M* and the tank weights (w = q = 0)."""
    model = SubmarineModel(params())
    c, g, hl = model.c, model.g, model.hl
    weights = np.asarray(tanks_kg) * g
    force = c.Zstar * hl[2] * U15 ** 2 + weights.sum()
    moment = c.Mstar * hl[3] * U15 ** 2 - (weights * model.tank_x).sum()
    return np.linalg.solve([[c.Zds * hl[2], c.Zdb * hl[2]], [c.Mds * hl[3], c.Mdb * hl[3]]],
                           [-force * U15 ** -2, -moment * U15 ** -2])


def test_s15_ends_on_the_dead_zone_corner_with_the_planes_of_the_ballast_left():
    # S15 (0.08 ft/s): the pump stops as the errors enter the dead zones, so the boat is left
    # out of trim by their footprint and the planes hold exactly that residual ballast
    tc = trim_controller(act=True)
    r = simulate(250.0, autopilot=lqr('drurey1975'), trim=tc,
                 initial=out_of_trim((23420, -2720, 2720)))
    assert np.all(r['lineup'][r['t'] > 200.0] == 0)
    assert -0.08 * FT < r['e_w'][-1] < -0.9 * 0.08 * FT
    assert -0.0008 < r['e_q'][-1] < -0.85 * 0.0008
    heavy = (r['aux'][-1] - SubmarineModel(params()).trim_ballast()[0]) / LB
    assert 15000.0 < heavy < 20000.0
    ds, db = static_planes([r['aux'][-1], r['fwd'][-1], r['aft'][-1]])
    assert math.degrees(r['stern'][-1]) == pytest.approx(math.degrees(ds), abs=0.05)
    assert math.degrees(r['fairwater'][-1]) == pytest.approx(math.degrees(db), abs=0.15)
    assert math.degrees(db) > 1.5


def test_no_pump_run_or_stop_shorter_than_the_minimum_run_time():
    tc = trim_controller(act=True, min_run_time=20.0)
    r = simulate(250.0, autopilot=lqr('drurey1975'), trim=tc,
                 initial=out_of_trim((23420, -2720, 2720)))
    changes = np.nonzero(np.diff(r['lineup']))[0] + 1
    assert changes.size >= 3
    held = np.diff(r['t'][changes])            # every line-up between two changes, pump off too
    assert held.min() == pytest.approx(20.0, abs=0.05)


def test_minimum_run_time_holds_a_line_up_and_a_stop_on_synthetic_errors():
    dt = 0.1
    tc = trim_controller(act=True, error_filter_tau=0.0, min_run_time=5.0, dt=dt)

    def tick(t, e_w):
        tc.state = np.array([e_w * FT, 0.0])
        return tc.update(t, 0.0, 0.0, 0.0, 0.0, 0.0, U15).lineup

    assert tick(0.0, -0.1) == 1                        # heavy: a run starts at once
    assert tick(0.1, 0.0) == 1                         # error back in the dead zone: run goes on
    assert tick(4.9, 0.0) == 1
    assert tick(5.0 - 0.4 * dt, 0.0) == 0              # stops on the tick nearest to 5 s
    assert tick(5.5, -0.1) == 0                        # a stop is held as long
    assert tick(9.7, 0.1) == 0
    assert tick(10.0, 0.1) == 2                        # then light: sea to auxiliary
    no_hold = trim_controller(act=True, error_filter_tau=0.0, min_run_time=0.0, dt=1e-9)
    no_hold.state = np.array([-0.1 * FT, 0.0])
    assert no_hold.update(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, U15).lineup == 1
    no_hold.state = np.zeros(2)
    assert no_hold.update(0.1, 0.0, 0.0, 0.0, 0.0, 0.0, U15).lineup == 0


def test_automatic_trim_from_out_of_trim_start_without_reversal():
    # S16 conditions (dead zones 0.04 ft/s and 0.0008 rad/s), reconstructed out-of-trim start
    tc = trim_controller(act=True, deadzone_w=0.04 * FT)
    r = simulate(400.0, autopilot=lqr('drurey1975'), trim=tc,
                 initial=out_of_trim((23420, -2720, 2720)))
    used = set(np.unique(r['lineup']).astype(int)) - {0}
    assert used and not ({1, 2} <= used) and not ({3, 4} <= used)     # never reversed
    late = r['t'] > 350.0
    assert np.all(r['lineup'][late] == 0)
    assert np.all(np.abs(np.degrees(r['stern'][late])) < 1.0)
    assert np.all(np.abs(np.degrees(r['fairwater'][late])) < 1.0)
    total = r['aux'] + r['fwd'] + r['aft']
    transferred = np.diff(total)[np.isin(r['lineup'][:-1], (3, 4))]
    assert np.all(np.abs(transferred) < 1e-9)                  # trim moves conserve water


def test_ordered_heavy_condition_is_pumped_in():
    # thesis L2458-2477: the bias in the model's W equation makes the pump flood until the boat
    # is heavy by the order (within the 0.02 ft/s dead zone)
    order = 20000 * LB
    tc = trim_controller(act=True, ordered_weight=order)
    r = simulate(400.0, autopilot=lqr('full'), trim=tc, initial=out_of_trim((0, 0, 0)))
    base = SubmarineModel(params()).trim_ballast()[0]
    gained = (r['aux'][-1] - base) / LB
    assert 10000.0 < gained < 30000.0
    assert set(np.unique(r['lineup']).astype(int)) - {0} <= {2, 3, 4}


def test_disengaged_in_a_turn():
    tc = trim_controller(act=True)
    r = simulate(60.0, autopilot=lqr('drurey1975'), trim=tc, initial=out_of_trim((30000, 0, 0)),
                 rudder=lambda t: math.radians(10.0))
    assert tc.mode == trimlaw.DISENGAGED
    assert np.all(r['lineup'][r['t'] > 5.0] == 0)


def test_dead_zone_logic_and_priority_on_synthetic_errors():
    tc = trim_controller(act=True, error_filter_tau=0.0, min_run_time=0.0, dt=1e-6)
    # heave error beyond the dead zone wins over a pitch-rate error (weight first)
    tc.state = np.array([-0.1 * FT, 0.01])
    d = tc.update(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, U15)
    assert d.mode == trimlaw.HEAVY and d.lineup == 1
    tc.state = np.array([0.05 * FT, 0.002])
    assert tc.update(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, U15).mode == trimlaw.HEAVY_FORWARD
    tc.state = np.array([0.05 * FT, 0.0005])
    assert tc.update(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, U15).mode == trimlaw.IN_TRIM


@pytest.mark.parametrize('kw', [{'deadzone_w': -1.0}, {'ordered_weight': float('inf')},
                                {'zq_term': 'bad'}, {'min_run_time': -1.0}])
def test_invalid_trim_parameter_raises(kw):
    with pytest.raises(ParameterError):
        trim_controller(**kw)
