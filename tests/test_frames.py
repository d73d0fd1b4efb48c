"""NED/FRD <-> ENU/FLU conversion: the one place the conventions meet."""
import math

import numpy as np
import pytest

from vessel_sim import frames
from vessel_sim.models.equations import rotation_ned_from_body
from vessel_sim.models.products import kinematics


def test_positions_and_body_vectors():
    assert frames.ned_to_enu([1.0, 2.0, 3.0]).tolist() == [2.0, 1.0, -3.0]
    assert frames.frd_to_flu([1.0, 2.0, 3.0]).tolist() == [1.0, -2.0, -3.0]


@pytest.mark.parametrize('heading_deg, forward_enu', [
    (0.0, (0.0, 1.0, 0.0)),     # north
    (90.0, (1.0, 0.0, 0.0)),    # east
    (180.0, (0.0, -1.0, 0.0)),
    (270.0, (-1.0, 0.0, 0.0)),
])
def test_heading_maps_to_enu_yaw(heading_deg, forward_enu):
    R = frames.rotation_enu_from_flu(0.0, 0.0, math.radians(heading_deg))
    np.testing.assert_allclose(R @ [1.0, 0.0, 0.0], forward_enu, atol=1e-12)


def test_marine_pitch_up_is_nose_up_in_enu():
    R = frames.rotation_enu_from_flu(0.0, math.radians(10.0), 0.0)
    assert (R @ [1.0, 0.0, 0.0])[2] > 0.0          # bow up
    R = frames.rotation_enu_from_flu(math.radians(10.0), 0.0, 0.0)
    assert (R @ [0.0, 1.0, 0.0])[2] > 0.0          # starboard down = port (left) up


def test_quaternion_round_trip():
    rng = np.random.default_rng(3)
    for _ in range(200):
        roll, pitch = rng.uniform(-1.4, 1.4, 2)
        heading = rng.uniform(0.0, 2 * math.pi)
        q = frames.enu_quaternion_from_marine(roll, pitch, heading)
        assert abs(np.linalg.norm(q) - 1.0) < 1e-12
        back = frames.marine_from_enu_quaternion(q)
        np.testing.assert_allclose(back, (roll, pitch, heading), atol=1e-9)
        np.testing.assert_allclose(frames.matrix_from_quaternion(q),
                                   frames.rotation_enu_from_flu(roll, pitch, heading), atol=1e-12)


def test_kinematics_surge_at_heading_moves_along_heading():
    eta = np.array([0, 0, 0, 0, 0, math.radians(30.0)])
    nu = np.array([2.0, 0, 0, 0, 0, 0])
    d = kinematics(eta, nu)
    np.testing.assert_allclose(d[0:2], [2 * math.cos(math.radians(30)),
                                        2 * math.sin(math.radians(30))])
    R = rotation_ned_from_body(0.3, -0.2, 1.0)
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
