"""Thrust allocation (vessel_control/laws/allocation.py): exact when feasible, never beyond a
thruster limit, wrench direction kept when saturated; weighted pseudo-inverse; bad input."""
import math

import numpy as np
import pytest

from vessel_control.laws.allocation import ThrustAllocator

# The ROV's configuration matrix (docs/rov.md#layout-and-configuration-matrix): L3 = L4 = 0.30 m,
# e = 45 deg; rows X, Y, Z, N
C = math.cos(math.radians(45.0))
T_ROV = np.array([[1.0, 1.0, 0.0, 0.0], [0.0, 0.0, -C, C], [0.0, 0.0, C, C],
                  [0.30, -0.30, 0.0, 0.0]])
FMIN, FMAX = np.full(4, -70.0), np.full(4, 100.0)


def rov_allocator():
    return ThrustAllocator(T_ROV, FMIN, FMAX)


def random_directions(rng, n):
    d = rng.normal(size=(n, 4))
    return d / np.linalg.norm(d, axis=1, keepdims=True)


def test_feasible_wrenches_are_reproduced_exactly():
    alloc, rng = rov_allocator(), np.random.default_rng(1)
    for tau in random_directions(rng, 300) * rng.uniform(0.0, 30.0, size=(300, 1)):
        result = alloc.update(0.0, tau)
        if result.saturated:
            continue
        assert result.scale == 1.0
        assert result.achieved == pytest.approx(tau, abs=1e-9)
        assert T_ROV @ result.thrust == pytest.approx(tau, abs=1e-9)
    # small demands are all inside the attainable set
    small = random_directions(rng, 100) * 5.0
    assert not any(alloc.update(0.0, tau).saturated for tau in small)


def test_unit_demands_follow_the_seed_distribution_table():
    alloc = rov_allocator()
    c = math.cos(math.radians(45.0))
    cases = {0: [5.0, 5.0, 0, 0], 3: [10.0 / 0.6, -10.0 / 0.6, 0, 0],
             1: [0, 0, -5.0 / c, 5.0 / c], 2: [0, 0, 5.0 / c, 5.0 / c]}
    for row, expected in cases.items():
        tau = np.zeros(4)
        tau[row] = 10.0
        assert alloc.update(0.0, tau).thrust == pytest.approx(expected, abs=1e-9)


def test_thrust_never_exceeds_a_limit_and_direction_is_kept():
    alloc, rng = rov_allocator(), np.random.default_rng(2)
    saturated = 0
    for tau in random_directions(rng, 2000) * rng.uniform(10.0, 2000.0, size=(2000, 1)):
        result = alloc.update(0.0, tau)
        assert np.all(result.thrust <= FMAX + 1e-9) and np.all(result.thrust >= FMIN - 1e-9)
        assert result.achieved == pytest.approx(T_ROV @ result.thrust, abs=1e-9)
        if result.saturated:
            saturated += 1
            assert 0.0 < result.scale < 1.0
            # same direction: achieved is a positive multiple of the demand
            tolerance = 1e-7 * np.abs(tau).max()
            assert result.achieved == pytest.approx(result.scale * tau, abs=tolerance)
            # on the boundary of the attainable set: some thruster at its limit
            at_limit = np.isclose(result.thrust, FMAX) | np.isclose(result.thrust, FMIN)
            assert at_limit.any()
    assert saturated > 1000


def test_per_thruster_clipping_would_have_turned_the_wrench():
    # A big sway + yaw demand: clipping thrusters one by one changes the ratio Y/N,
    # the allocator keeps it.
    alloc = rov_allocator()
    tau = np.array([150.0, 200.0, 0.0, 60.0])
    result = alloc.update(0.0, tau)
    clipped = np.clip(np.linalg.solve(T_ROV, tau), FMIN, FMAX)
    wrench_clipped = T_ROV @ clipped
    direction = tau / np.linalg.norm(tau)
    assert abs(np.dot(wrench_clipped, direction) / np.linalg.norm(wrench_clipped)) < 0.999
    assert np.dot(result.achieved, direction) / np.linalg.norm(result.achieved) == \
        pytest.approx(1.0, abs=1e-12)


def test_asymmetric_bounds_are_respected():
    alloc = ThrustAllocator(T_ROV, [-20.0, -30.0, -40.0, -50.0], [60.0, 70.0, 80.0, 90.0])
    rng = np.random.default_rng(3)
    for tau in random_directions(rng, 500) * 300.0:
        f = alloc.update(0.0, tau).thrust
        assert np.all(f <= np.array([60.0, 70.0, 80.0, 90.0]) + 1e-9)
        assert np.all(f >= np.array([-20.0, -30.0, -40.0, -50.0]) - 1e-9)


def test_weighted_pseudo_inverse_is_the_minimum_weighted_effort_solution():
    # Redundant 3-DOF, 4-thruster layout (e.g. four vectored horizontal thrusters).
    s = math.sqrt(0.5)
    T = np.array([[s, s, -s, -s], [-s, s, -s, s], [0.3, -0.3, -0.3, 0.3]])
    weights = np.array([1.0, 4.0, 1.0, 2.0])
    alloc = ThrustAllocator(T, -50.0, 50.0, weights=weights)
    tau = np.array([10.0, -4.0, 2.0])
    f = alloc.update(0.0, tau).thrust
    # independent solution: minimum-norm least squares in the scaled variable g = W^1/2 f
    root = np.sqrt(weights)
    g, *_ = np.linalg.lstsq(T / root, tau, rcond=None)
    assert f == pytest.approx(g / root, abs=1e-9)
    assert T @ f == pytest.approx(tau, abs=1e-9)


@pytest.mark.parametrize('bad', [[np.nan, 0, 0, 0], [0, np.inf, 0, 0], [1.0, 2.0, 3.0]])
def test_invalid_demand_raises_value_error(bad):
    with pytest.raises(ValueError):
        rov_allocator().update(0.0, bad)


def test_invalid_configuration_is_refused():
    with pytest.raises(ValueError):
        ThrustAllocator(np.zeros((4, 4)), FMIN, FMAX)
    with pytest.raises(ValueError):
        ThrustAllocator(T_ROV, np.zeros(4), FMAX)
    with pytest.raises(ValueError):
        ThrustAllocator(T_ROV, FMIN, FMAX, weights=[1.0, -1.0, 1.0, 1.0])
