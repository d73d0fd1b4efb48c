"""Hydrofoil run measures on synthetic series with known answers."""
import math

import numpy as np
import pytest

from vessel_sim.metrics import hydrofoil as hm

FT = 0.3048


def test_first_order_response():
    tau = 0.8
    t = np.arange(0.0, 20.0, 0.001)
    y = 3.0 + 2.0 * (1.0 - np.exp(-t / tau))
    r = hm.response(t, y, 3.0, 5.0)
    assert r['rise_time'] == pytest.approx(tau * math.log(9.0), rel=1e-3)
    assert r['overshoot_pct'] == pytest.approx(0.0, abs=1e-6)
    assert r['settling_time'] == pytest.approx(tau * math.log(50.0), rel=1e-3)
    assert r['steady_offset'] == pytest.approx(0.0, abs=1e-6)


def test_second_order_overshoot_and_downward_step():
    zeta, wn = 0.5, 2.0
    wd = wn * math.sqrt(1 - zeta ** 2)
    t = np.arange(0.0, 15.0, 0.0005)
    s = 1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / math.sqrt(1 - zeta ** 2)
                                      * np.sin(wd * t))
    y = 11.5 - 2.0 * s          # a step down of 2: same overshoot in % of the change
    r = hm.response(t, y, 11.5, 9.5)
    assert r['overshoot_pct'] == pytest.approx(100 * math.exp(-zeta * math.pi
                                                              / math.sqrt(1 - zeta ** 2)), rel=1e-3)
    # 2 % envelope estimate 4 / (zeta wn) bounds the settling time
    assert 2.0 < r['settling_time'] < 4.0 / (zeta * wn) + 0.5


def test_offset_measured_and_still_moving_is_nan():
    t = np.linspace(0.0, 10.0, 1001)
    y = np.minimum(t / 5.0, 1.0) * 0.9      # stops at 90 % of the commanded step at t = 5
    r = hm.response(t, y, 0.0, 1.0)
    assert r['steady_offset'] == pytest.approx(-0.1, abs=1e-9)
    assert r['rise_time'] == pytest.approx(0.8 * 5.0, rel=1e-6)         # 10 % -> 90 % of 0.9
    assert r['settling_time'] == pytest.approx(0.98 * 5.0, abs=0.011)
    assert r['overshoot_pct'] == 0.0
    ramp = hm.response(t, 0.1 * t, 0.0, 2.0)     # never stops: the last 10 % still move
    assert math.isnan(ramp['settling_time'])


def test_time_at_limit_and_broaching_edges():
    t = np.arange(0.0, 10.0, 0.1)
    flap = np.where((t >= 2.0 - 1e-9) & (t < 3.5 - 1e-9), -5 * math.pi / 180, 0.01)
    assert hm.time_at_limit(t, flap, 5 * math.pi / 180) == pytest.approx(1.5)
    assert hm.count_broaching([False, True, True, False, True, False]) == 2
    assert hm.count_broaching([True, False, True]) == 2
    assert hm.count_broaching([]) == 0


def test_vertical_acceleration_at_cg_and_bow():
    w_, a, q0, arm = 3.0, 0.2, 0.01, 20.0
    t = np.arange(0.0, 10.0, 0.001)
    euler = np.zeros((len(t), 3))
    vel = np.column_stack([np.full(len(t), 18.0), np.zeros(len(t)), a * w_ * np.cos(w_ * t)])
    rates = np.column_stack([np.zeros(len(t)), q0 * np.cos(w_ * t), np.zeros(len(t))])
    cg = hm.vertical_acceleration(t, euler, vel, rates, np.zeros(3))
    bow = hm.vertical_acceleration(t, euler, vel, rates, np.array([arm, 0.0, 0.0]))
    inner = slice(10, -10)
    # heave down a w cos(wt) -> acceleration up a w^2 sin(wt); bow adds arm q0 (-w sin wt)
    assert cg[inner] == pytest.approx((a * w_ ** 2 * np.sin(w_ * t))[inner], abs=1e-4)
    assert bow[inner] == pytest.approx((a * w_ ** 2 * np.sin(w_ * t)
                                        - arm * q0 * w_ * np.sin(w_ * t))[inner], abs=1e-4)


def _series(t, down, pitch=None, roll=None, flap_forward=None, heave=None):
    n = len(t)
    z = np.zeros(n)
    st = {'t': t, 'north': 18.288 * t, 'east': z, 'down': down,
          'roll': z if roll is None else roll, 'pitch': z if pitch is None else pitch,
          'heading': z, 'surge': np.full(n, 18.288), 'sway': z,
          'heave': z if heave is None else heave, 'roll_rate': z, 'pitch_rate': z,
          'yaw_rate': z}
    act = {'t': t, 'flaps.forward': z if flap_forward is None else flap_forward,
           'flaps.aft_mid': z, 'flaps.aft_port': z, 'flaps.aft_starboard': z}
    return {'/hydrofoil/state': st, '/hydrofoil/actuators': act}


def _scenario(height_ft, environment=None):
    return {'vessel': 'hydrofoil', 'seed': 1, 'environment': environment or {},
            'setpoints': [{'t': 0.0, 'topic': 'setpoint/height_pitch_roll',
                           'type': 'vessel_msgs/msg/HeightPitchRollSetpoint',
                           'fields': {'height': height_ft * FT, 'pitch': 0.0, 'roll': 0.0}}]}


def test_height_step_entry_point():
    t = np.arange(0.0, 10.0, 0.01)
    h = (9.5 + 2.0 * (1 - np.exp(-t / 0.5))) * FT
    flap = np.where(t < 0.6, 5 * math.pi / 180, 0.0)
    series = _series(t, -h, flap_forward=flap)
    series['/hydrofoil/height'] = {'t': t[::4], 'range': h[::4] + 0.1 * FT}    # 0.1 ft offset
    m = hm.height_step(series, _scenario(11.5))
    assert m['sensor_height_steady_offset'] == pytest.approx(0.1 * FT, abs=1e-6)
    assert m['height_step_ft'] == pytest.approx(2.0)
    assert m['height_rise_time'] == pytest.approx(0.5 * math.log(9.0), rel=1e-2)
    assert m['height_overshoot_pct'] == pytest.approx(0.0, abs=1e-3)
    assert m['time_at_flap_limit_forward'] == pytest.approx(0.6, abs=0.011)
    assert m['time_at_flap_limit_aft_mid'] == 0.0
    assert m['broaching_count'] == 0
    assert m['min_forward_foil_submergence_ft'] == pytest.approx(15.5 - 11.5, abs=1e-3)


def test_broaching_counted_from_state():
    t = np.arange(0.0, 10.0, 0.1)
    h = np.full(len(t), 11.5 * FT)
    h[(t > 2) & (t < 3)] = 16.0 * FT        # forward foil (15.5 ft below the CG) out
    h[(t > 6) & (t < 6.55)] = 16.0 * FT
    m = hm.heave_disturbance(_series(t, -h), _scenario(11.5))
    assert m['broaching_count'] == 2
    assert m['time_broached'] == pytest.approx(0.9 + 0.5, abs=1e-9)
    assert m['peak_height_deviation_ft'] == pytest.approx(4.5)


def test_seaway_entry_point_on_a_known_heave():
    t = np.arange(0.0, 60.0, 0.01)
    a, w_ = 0.1, 2 * math.pi * 26 / 55.0      # whole periods in the 5-60 s window
    h = 11.5 * FT + a * np.sin(w_ * t)
    heave = -a * w_ * np.cos(w_ * t)          # down velocity
    sea = {'waves': {'type': 'regular', 'height': 0.01, 'period': 5.0}}
    m = hm.seaway(_series(t, -h, heave=heave), _scenario(11.5, sea))
    assert m['rms_vertical_acceleration_cg'] == pytest.approx(a * w_ ** 2 / math.sqrt(2), rel=1e-3)
    assert m['rms_vertical_acceleration_bow'] == pytest.approx(m['rms_vertical_acceleration_cg'],
                                                               rel=1e-9)
    assert m['rms_height_error'] == pytest.approx(a / math.sqrt(2), rel=1e-3)
    assert m['broaching_count'] == 0
