"""NED/FRD (marine, inside the models) <-> ENU/FLU (ROS REP-103, on standard topics).

The only place where the conventions meet. World: ENU x = east, y = north, z = up.
Body: FLU x = forward, y = left (port), z = up. Quaternions are (x, y, z, w) like geometry_msgs.
"""
import numpy as np

from .models.base import rotation_ned_from_body

# v_enu = NED_TO_ENU @ v_ned ; v_flu = FRD_TO_FLU @ v_frd (both are their own inverse)
NED_TO_ENU = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
FRD_TO_FLU = np.diag([1.0, -1.0, -1.0])


def ned_to_enu(v):
    return NED_TO_ENU @ np.asarray(v, dtype=float)


def frd_to_flu(v):
    return FRD_TO_FLU @ np.asarray(v, dtype=float)


flu_to_frd = frd_to_flu
enu_to_ned = ned_to_enu


def rotation_enu_from_flu(roll, pitch, heading):
    """Body FLU -> world ENU rotation matrix for marine Euler angles (ZYX, NED/FRD)."""
    return NED_TO_ENU @ rotation_ned_from_body(roll, pitch, heading) @ FRD_TO_FLU


def quaternion_from_matrix(R):
    """Unit quaternion (x, y, z, w) of a rotation matrix, w >= 0."""
    m = R
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0.0:
        s = 2.0 * np.sqrt(tr + 1.0)
        q = [(m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, 0.25 * s]
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2])
        q = [0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s, (m[2, 1] - m[1, 2]) / s]
    elif m[1, 1] > m[2, 2]:
        s = 2.0 * np.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2])
        q = [(m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s, (m[0, 2] - m[2, 0]) / s]
    else:
        s = 2.0 * np.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1])
        q = [(m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s, (m[1, 0] - m[0, 1]) / s]
    q = np.array(q)
    q /= np.linalg.norm(q)
    return q if q[3] >= 0.0 else -q


def matrix_from_quaternion(q):
    x, y, z, w = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def enu_quaternion_from_marine(roll, pitch, heading):
    """Orientation of base_link (FLU) in odom (ENU) from marine Euler angles."""
    return quaternion_from_matrix(rotation_enu_from_flu(roll, pitch, heading))


def marine_from_enu_quaternion(q):
    """Marine (roll, pitch, heading) from a base_link-in-ENU quaternion; heading in [0, 2 pi)."""
    R_ned = NED_TO_ENU @ matrix_from_quaternion(q) @ FRD_TO_FLU
    pitch = -np.arcsin(np.clip(R_ned[2, 0], -1.0, 1.0))
    roll = np.arctan2(R_ned[2, 1], R_ned[2, 2])
    heading = np.arctan2(R_ned[1, 0], R_ned[0, 0]) % (2.0 * np.pi)
    return roll, pitch, heading


def covariance_frd_to_flu(cov3):
    """Rotate a 3x3 covariance from FRD to FLU axes (sign flips leave the diagonal unchanged)."""
    return FRD_TO_FLU @ np.asarray(cov3) @ FRD_TO_FLU


def covariance_ned_to_enu(cov3):
    return NED_TO_ENU @ np.asarray(cov3) @ NED_TO_ENU
