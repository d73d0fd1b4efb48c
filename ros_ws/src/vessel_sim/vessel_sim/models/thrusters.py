"""A vessel's thruster set as data: the `model.thrusters` list of its parameter file, one entry
per thruster, and what follows from it (the thrust configuration matrix). Read by the plant's
model, the thrust allocator and the robot description, so the geometry -> matrix mapping exists
once. No ROS imports.

An entry (SI after unit conversion, body axes FRD: x forward, y starboard, z down):

    name:       the thruster's name (ActuatorState.thruster_names, its link in the URDF)
    position:   [x, y, z] of the point its thrust acts at [m], from the body origin (the CG)
    direction:  [x, y, z] unit vector along which a positive thrust pushes the vehicle
    thrust_min: the most negative (astern) thrust [N], < 0
    thrust_max: the largest positive (ahead) thrust [N], > 0
    dynamics:   a mapping of the constants of the vessel model's thruster dynamics (the model
                reads and checks them; optional, default none)

The generalised force of thrusts f (one per thruster, positive along its direction) is
tau = [X, Y, Z, K, M, N] = B f, column j of B being [d_j; r_j x d_j]: the force along the
direction and its moment about the origin (K roll, M pitch, N yaw about +z, bow to starboard).
A row that is zero for every thruster is a degree of freedom the set cannot push: `rows` lists
the others, and `configuration` is B reduced to them, the matrix an allocator inverts.
"""
import numpy as np

from ..param_reader import ParamReader
from .base import ParameterError

AXES = ('X', 'Y', 'Z', 'K', 'M', 'N')                               # rows of `wrench_matrix`
AXIS_NAMES = ('surge', 'sway', 'heave', 'roll', 'pitch', 'yaw')     # the motion each row drives
UNIT_TOLERANCE = 1e-9       # |direction| = 1 within this (rounding of the numbers as written)
# An entry of B below this is zero: a moment arm under a nanometre, the rounding left by a
# position written to 16 digits along a direction through the origin.
ZERO = 1e-9


class ThrusterSet:
    """The thrusters of `entries` (the parameter file's list, in SI); errors name
    `key`.<index>.<field>, e.g. thrusters.2.direction."""

    def __init__(self, entries, key='thrusters'):
        if not isinstance(entries, list) or not entries:
            raise ParameterError(key, entries, 'a list of thrusters, each a mapping of name, '
                                 'position, direction, thrust_min, thrust_max and dynamics')
        readers = [ParamReader(entry, f'{key}.{i}') for i, entry in enumerate(entries)]
        self.names = tuple(r.string('name', None) for r in readers)
        for i, name in enumerate(self.names):
            if name in self.names[:i]:
                raise ParameterError(f'{key}.{i}.name', name, 'a name no other thruster has')
        self.positions = np.array([r.vector('position', 3, None) for r in readers])
        self.axes = np.array([_unit(r, 'direction') for r in readers])
        self.thrust_min = np.array([r.number('thrust_min', None, high=0.0, high_open=True)
                                    for r in readers])
        self.thrust_max = np.array([r.number('thrust_max', None, low=0.0, low_open=True)
                                    for r in readers])
        self.dynamics = tuple(_mapping(r, 'dynamics') for r in readers)
        for r in readers:
            r.finish()
        moments = np.cross(self.positions, self.axes)
        self.wrench_matrix = np.vstack([self.axes.T, moments.T])         # 6 x n
        self.rows = tuple(i for i in range(6) if np.any(np.abs(self.wrench_matrix[i]) > ZERO))
        self.configuration = self.wrench_matrix[list(self.rows)]       # len(rows) x n

    def __len__(self):
        return len(self.names)


def axis_names(rows):
    """'surge, sway and yaw' for the rows (0, 1, 5) of the wrench."""
    names = [AXIS_NAMES[i] for i in rows]
    return names[0] if len(names) == 1 else ', '.join(names[:-1]) + ' and ' + names[-1]


def _unit(reader, key):
    v = reader.vector(key, 3, None)
    if abs(float(np.linalg.norm(v)) - 1.0) > UNIT_TOLERANCE:
        raise ParameterError(reader.name(key), v.tolist(),
                             f'a unit vector [x, y, z] (body FRD, |d| = 1 within '
                             f'{UNIT_TOLERANCE:g})')
    return v


def _mapping(reader, key):
    v = reader.raw(key, None)
    if v is None:
        return {}
    if not isinstance(v, dict):
        raise ParameterError(reader.name(key), v, "a mapping of the model's thruster constants")
    return dict(v)
