"""Ground-truth inputs for the sensor tests: a vessel at rest or in uniform motion."""
import math

import numpy as np

from vessel_sim.models.base import Truth
from vessel_sim.models.equations import GRAVITY, rotation_ned_from_body

G = GRAVITY
DEG = math.pi / 180.0


def truth(t=0.0, position=(0.0, 0.0, 5.0), euler=(0.0, 0.0, 0.0), velocity=(0.0, 0.0, 0.0),
          rates=(0.0, 0.0, 0.0), water=None, extra=None):
    """A vessel at rest (or moving uniformly): specific force = -gravity in body axes."""
    euler = np.array(euler, dtype=float)
    rot = rotation_ned_from_body(*euler)
    return Truth(t=t, position=np.array(position, dtype=float), euler=euler,
                 velocity=np.array(velocity, dtype=float),
                 angular_velocity=np.array(rates, dtype=float),
                 specific_force=-rot.T @ np.array([0.0, 0.0, G]),
                 water_velocity=np.array(velocity if water is None else water, dtype=float),
                 extra=extra or {})
