"""The test boat as shapes: its hull and a link per thruster (x along its thrust)."""
import math

from vessel_sim.description.parts import Link, Visual, flu
from vessel_sim.models.thrusters import ThrusterSet

HULL = (2.0, 1.0, 0.4)      # [m] length, beam, height


def parts(params, sensors):
    """(base_link visuals, [Link], sensor marker size) from the model parameters (SI)."""
    links = []
    thrusters = ThrusterSet(params['thrusters'], 'model.thrusters')
    for name, position, direction in zip(thrusters.names, thrusters.positions, thrusters.axes):
        axis = flu(direction)
        rpy = (0.0, -math.asin(axis[2]), math.atan2(axis[1], axis[0]))
        duct = Visual('cylinder', (0.08, 0.15), rpy=(0.0, 0.5 * math.pi, 0.0), material='thruster')
        links.append(Link(f'thruster_{name}_link', f'thruster_{name}_joint', 'base_link',
                          flu(position), rpy, (duct,)))
    return (Visual('box', HULL, (0.0, 0.0, 0.0)),), links, 0.05
