"""Thruster layout of the inspection ROV (docs/rov.md#layout-and-configuration-matrix) as a thrust
configuration matrix.

Shared by the plant model and the thrust allocator (which must not import the model itself),
so the geometry -> matrix mapping exists once. No ROS imports.

Body axes FRD (x forward, y starboard, z down); generalised force tau = [X, Y, Z, N] with N the
yaw moment about +z (positive turns the bow to starboard). tau = T @ f, f = thrusts [N] of
F1..F4, each positive along the thruster's positive axis:

- F1: horizontal, thrust line at lateral arm L3 to PORT (y = -L3), positive axis = forward (+x).
  X += F1, N = -y * Fx = +L3 * F1.
- F2: horizontal, arm L4 to STARBOARD (y = +L4), positive axis = forward. X += F2, N = -L4 * F2.
- F3: port inclined thruster, positive axis (0, -cos e, +sin e): pushes to port and down.
- F4: starboard inclined thruster, positive axis (0, +cos e, +sin e): pushes to starboard and down.

The inclined thrusters' axes are taken to pass through the roll axis (a "V" under the frame), and
all four act at the centre of gravity's height and x, so they load only surge, sway, heave and yaw,
the four degrees of freedom the seed models [CHOICE]. The inverse of T is the seed's distribution
table: surge F -> (F L4, F L3)/(L3 + L4) on F1, F2; yaw M -> (M, -M)/(L3 + L4); sway F ->
(-0.5 F, 0.5 F)/cos e on F3, F4; heave F -> (0.5 F, 0.5 F)/sin e (heave F positive = down).
"""
import math

import numpy as np

THRUSTER_NAMES = ('F1_port_horizontal', 'F2_starboard_horizontal', 'F3_port_inclined',
                  'F4_starboard_inclined')


def configuration_matrix(arm_port, arm_starboard, inclination):
    """4x4 T with tau = [X, Y, Z, N] (FRD) = T @ [F1, F2, F3, F4]; arms [m], inclination [rad]."""
    c, s = math.cos(inclination), math.sin(inclination)
    return np.array([
        [1.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, -c, c],
        [0.0, 0.0, s, s],
        [arm_port, -arm_starboard, 0.0, 0.0],
    ])


def thruster_axes(inclination):
    """Unit vectors (rows, body FRD) of each thruster's positive thrust direction."""
    c, s = math.cos(inclination), math.sin(inclination)
    return np.array([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, -c, s], [0.0, c, s]])


def from_params(model_params):
    """(T, thrust_min, thrust_max) from a `model:` parameter section in SI (params/rov.yaml)."""
    T = configuration_matrix(float(model_params['arm_port']),
                             float(model_params['arm_starboard']),
                             float(model_params['inclination']))
    fmax = np.full(4, float(model_params['thrust_forward_max']))
    fmin = np.full(4, -float(model_params['thrust_reverse_max']))
    return T, fmin, fmax
