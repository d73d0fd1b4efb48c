"""The plain-Python equations the models, sensors and controllers share: standard gravity, the
body-to-NED rotation and the Euler-rate matrix (ZYX angles, NED/FRD), angle wrapping and a
rate-limited first-order actuator. numba compiles them for the models' equations too
(models/jit.py registers them), so each exists once. No imports of the package.
"""
import math

import numpy as np

GRAVITY = 9.80665  # m/s^2, standard gravity


def rotation_ned_from_body(roll, pitch, yaw):
    """R such that v_ned = R @ v_body (ZYX Euler angles, docs/frames-and-units.md#model-frames)."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array((   # rows as tuples: nested lists take numba seconds to compile
        (cy * cp, -sy * cr + cy * sp * sr, sy * sr + cy * cr * sp),
        (sy * cp, cy * cr + sr * sp * sy, -cy * sr + sp * sy * cr),
        (-sp, cp * sr, cp * cr),
    ))


def euler_rate_matrix(roll, pitch):
    """T such that d(roll, pitch, yaw)/dt = T @ (p, q, r); singular at pitch = +-90 deg."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, tp = math.cos(pitch), math.tan(pitch)
    return np.array((
        (1.0, sr * tp, cr * tp),
        (0.0, cr, -sr),
        (0.0, sr / cp, cr / cp),
    ))


def wrap_angle(a):
    """Wrap to (-pi, pi]."""
    return -((-a + np.pi) % (2.0 * np.pi) - np.pi)


def first_order_rate_limited(position, command, time_constant, rate_limit):
    """Derivative of an actuator following `command` with a first-order lag and a rate limit
    (floats)."""
    rate = (command - position) / time_constant if time_constant > 0 else 0.0
    return min(max(rate, -rate_limit), rate_limit)
