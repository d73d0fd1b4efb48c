"""Nomoto identification and the heading autopilot law (library mode, no ROS)."""
import math

import numpy as np
import pytest

from vessel_control.laws.heading import HeadingAutopilot
from vessel_control.laws.nomoto import identify
from vessel_sim.config import load_vessel_config
from vessel_sim.environment.world import Environment
from vessel_sim.models.base import rk4_step
from vessel_sim.parameters import ParameterError
from vessel_sim.models.ship import ShipModel

KN = 1852.0 / 3600.0


def test_identify_recovers_a_known_first_order_model():
    K, T, dt = 0.08, 70.0, 0.05
    t = np.arange(0.0, 1500.0, dt)
    delta = np.radians(10.0) * np.sign(np.sin(2 * math.pi * t / 300.0) + 1e-12)
    r = np.zeros_like(t)
    a = math.exp(-dt / T)
    for k in range(1, len(t)):      # exact discretisation, rudder held over the step
        r[k] = a * r[k - 1] + (1 - a) * K * delta[k - 1]
    # the fit integrates with the trapezoid rule; a held input differs by O(dt/T)
    nm = identify(t, r, delta)
    assert nm.K == pytest.approx(K, rel=2e-3)
    assert nm.T == pytest.approx(T, rel=2e-3)


def test_identify_rejects_a_record_without_rudder_motion():
    t = np.arange(0.0, 10.0, 0.1)
    with pytest.raises(ValueError):
        identify(t, np.zeros_like(t), np.zeros_like(t))


@pytest.fixture(scope='module')
def ship():
    return ShipModel(load_vessel_config('ship')['model'])


@pytest.mark.parametrize('knots,step_deg', [(8, 30.0), (22, 30.0), (22, 150.0)])
def test_course_change_settles_without_overshoot(ship, knots, step_deg):
    """Gains from the ship's own identified Nomoto pair (scripts/identify, 10/10 zig-zag)."""
    ap = HeadingAutopilot(k_prime=1.96, t_prime=3.58, length=210.0)
    x = ship.initial_state({'u': knots * KN})
    env, dt = Environment({}), 0.05
    cmd = {'rudder': np.array([0.0]), 'engine_order': np.array([x[14]])}
    target = math.radians(step_deg)
    change, orders = [], []
    duration = 6000.0 / knots * (2.0 if step_deg > 90 else 1.0)
    for k in range(int(duration / dt)):
        if k % 2 == 0:
            cmd['rudder'][0] = ap.update(k * dt, x[5], x[11], x[6], target)
            orders.append(cmd['rudder'][0])
        x = rk4_step(ship, k * dt, x, cmd, env, dt)
        change.append(math.degrees((x[5] + math.pi) % (2 * math.pi) - math.pi))
    change = np.array(change)
    assert change.max() - step_deg < 3.0                 # a few degrees at most
    assert abs(change[-1] - step_deg) < 0.5
    orders = np.array(orders)
    assert np.abs(orders).max() <= math.radians(35.0) + 1e-12
    assert np.abs(np.diff(orders)).max() <= math.radians(2.32) * 0.1 + 1e-12


def test_invalid_gains():
    with pytest.raises(ParameterError) as e:
        HeadingAutopilot(k_prime=-1.0, t_prime=3.0, length=210.0)
    assert e.value.name == 'k_prime'
    with pytest.raises(ParameterError):
        HeadingAutopilot(k_prime=2.0, t_prime=3.0, length=210.0, rudder_rate=float('inf'))
