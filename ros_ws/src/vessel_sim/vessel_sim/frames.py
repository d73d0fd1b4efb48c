"""NED/FRD (marine, inside the models) <-> ENU/FLU (ROS REP-103, on standard topics).

The only place where the conventions meet. World: ENU x = east, y = north, z = up.
Body: FLU x = forward, y = left (port), z = up. Quaternions are (x, y, z, w) like geometry_msgs.
The quaternion conversions are scalar closed forms (they run for every sample).
"""
import math

import numpy as np

from .models.equations import rotation_ned_from_body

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
    """Orientation (x, y, z, w), w >= 0, of base_link (FLU) in odom (ENU) from marine Euler
    angles: q_enu_flu = q_enu_ned * q_ned_frd(roll, pitch, heading) * q_frd_flu, the outer two
    being half turns about (1, 1, 0)/sqrt 2 and about x."""
    cr, sr = math.cos(0.5 * roll), math.sin(0.5 * roll)
    cp, sp = math.cos(0.5 * pitch), math.sin(0.5 * pitch)
    cy, sy = math.cos(0.5 * heading), math.sin(0.5 * heading)
    w = cr * cp * cy + sr * sp * sy          # q_ned_frd (ZYX)
    x = sr * cp * cy - cr * sp * sy
    y = cr * sp * cy + sr * cp * sy
    z = cr * cp * sy - sr * sp * cy
    h = math.sqrt(0.5)
    q = ((x + y) * h, (x - y) * h, (w - z) * h, (w + z) * h)
    return q if q[3] >= 0.0 else (-q[0], -q[1], -q[2], -q[3])


def marine_from_enu_quaternion(q):
    """Marine (roll, pitch, heading) from a base_link-in-ENU quaternion; heading in [0, 2 pi)."""
    x, y, z, w = q
    pitch = math.asin(min(1.0, max(-1.0, 2.0 * (x * z - y * w))))
    roll = math.atan2(2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y))
    heading = math.atan2(1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + z * w)) % (2.0 * math.pi)
    return roll, pitch, heading


def covariance_frd_to_flu(cov3):
    """Rotate a 3x3 covariance from FRD to FLU axes (sign flips leave the diagonal unchanged)."""
    return FRD_TO_FLU @ np.asarray(cov3) @ FRD_TO_FLU


def covariance_ned_to_enu(cov3):
    return NED_TO_ENU @ np.asarray(cov3) @ NED_TO_ENU
