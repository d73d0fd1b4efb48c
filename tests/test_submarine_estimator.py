"""Submarine helper laws: depth-rate/heave estimator and the vertical overshoot manoeuvre."""
import math

import numpy as np
import pytest

from vessel_sim.models.equations import GRAVITY, rotation_ned_from_body
from vessel_sim.parameters import ParameterError
from vessel_control.laws.heave_estimator import HeaveEstimator
from vessel_control.laws.vertical_overshoot import VerticalOvershoot


def specific_force(euler, accel_ned):
    """What an accelerometer reads for an earth-frame acceleration at an attitude."""
    R = rotation_ned_from_body(*euler)
    return R.T @ (np.asarray(accel_ned) - np.array([0.0, 0.0, GRAVITY]))


@pytest.mark.parametrize('bias', [0.0, 0.01])
def test_heave_estimator_tracks_a_sinusoidal_depth_rate(bias):
    est = HeaveEstimator(bandwidth=0.3)
    euler = (0.0, math.radians(3.0), 0.0)
    dt, w = 0.1, 0.05
    errors = []
    for k in range(3000):
        t = k * dt
        depth = 100.0 + 2.0 * math.sin(w * t)
        rate, acc = 2.0 * w * math.cos(w * t), -2.0 * w * w * math.sin(w * t)
        f = specific_force(euler, [0.0, 0.0, acc]) + np.array([0.0, 0.0, bias])
        est.update(t, depth, euler, f)
        if t > 100.0:
            errors.append(est.rate - rate)
    # a constant accelerometer bias b (body z, nearly down) biases the rate estimate by
    # +2 zeta b_down / wn (the second-order filter's steady error); without bias no lag
    expected = 2.0 * 0.9 * bias * math.cos(math.radians(3.0)) / 0.3
    assert np.max(np.abs(np.array(errors) - expected)) < 2e-3


def test_heave_velocity_from_depth_rate_and_pitch():
    est = HeaveEstimator()
    est.rate = 0.1
    pitch = math.radians(2.0)
    # z_dot = -u sin(theta) + w cos(theta): w = (z_dot + u sin(theta)) / cos(theta)
    w = est.heave_velocity(0.0, pitch, 7.72)
    assert -7.72 * math.sin(pitch) + w * math.cos(pitch) == pytest.approx(0.1)


def test_heave_estimator_rejects_bad_bandwidth():
    with pytest.raises(ParameterError):
        HeaveEstimator(bandwidth=0.0)


@pytest.mark.parametrize('variant,expected', [('overshoot', 1), ('zigzag', 3)])
def test_vertical_overshoot_reverses_at_the_check_pitch(variant, expected):
    law = VerticalOvershoot(math.radians(20.0), math.radians(5.0), variant)
    pitch_history = [0.0, -3.0, -5.5, -8.0, -2.0, 4.0, 6.0, 2.0, -6.0]
    orders = [math.degrees(law.update(float(i), math.radians(p)))
              for i, p in enumerate(pitch_history)]
    assert orders[:2] == [20.0, 20.0] and orders[2] == -20.0
    assert law.reversals == expected
    if variant == 'overshoot':
        assert all(o == -20.0 for o in orders[2:])
    else:
        assert orders[6] == 20.0 and orders[8] == -20.0


def test_vertical_overshoot_rejects_bad_parameters():
    with pytest.raises(ParameterError):
        VerticalOvershoot(plane_angle=0.0)
    with pytest.raises(ParameterError):
        VerticalOvershoot(variant='spiral')
