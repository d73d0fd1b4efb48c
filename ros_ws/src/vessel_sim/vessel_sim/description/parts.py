"""The parts of each vessel as simple shapes at its real dimensions, from its parameter file (no
ROS). Every length is in base_link (FLU, origin at the model's reference point, the CG); where the
parameter file has no number, the source is the vessel's docs page or a stated choice (visual
only: no model reads these shapes). docs/frames-and-units.md#tf-and-the-robot-description.

One function per vessel, named by its manifest's `description` (vessel_sim/registry.py):
f(model params SI, {name: Sensor}) -> (visuals of base_link, [Link], size of a sensor's marker).
A movable surface is a revolute Link whose position is the actuator state's value
(`state` = (section, key) of VesselModel.actuator_state), with the sign of ControlSurfaces.msg /
FoilFlaps.msg: rudder positive trailing edge to starboard (bow to starboard) about +z; planes and
flaps positive trailing edge down about -y (docs/frames-and-units.md#control-surfaces).
"""
import dataclasses
import math

from ..models.thrusters import ThrusterSet
from ..units import to_si

RUDDER_AXIS = (0.0, 0.0, 1.0)       # FLU z up: trailing edge (at -x) swings to -y, starboard
PLANE_AXIS = (0.0, -1.0, 0.0)       # about -y: trailing edge (at -x) swings down


@dataclasses.dataclass(frozen=True)
class Visual:
    shape: str                      # box (size x, y, z) | cylinder (radius, length along z)
    size: tuple
    xyz: tuple = (0.0, 0.0, 0.0)    # in the link's frame
    rpy: tuple = (0.0, 0.0, 0.0)
    material: str = 'hull'


@dataclasses.dataclass(frozen=True)
class Link:
    """A link below base_link and the joint that carries it (unprefixed names)."""
    name: str
    joint: str
    parent: str
    xyz: tuple                      # joint origin in the parent [m]
    rpy: tuple = (0.0, 0.0, 0.0)    # joint origin rotation, URDF roll-pitch-yaw (fixed axes)
    visuals: tuple = ()
    kind: str = 'fixed'             # fixed | revolute
    axis: tuple = (0.0, 0.0, 1.0)   # revolute: in the link's frame
    limit: float = 0.0              # revolute: |position| [rad]
    rate: float = 0.0               # revolute: |velocity| [rad/s]
    state: tuple = ()               # revolute: (section, key) of the actuator state


def flu(v):
    """A body FRD vector in base_link (FLU)."""
    return (float(v[0]), 0.0 - float(v[1]), 0.0 - float(v[2]))


def _surface(name, xyz, axis, limits, state, chord, span, thickness, along_y):
    """A control surface hinged at xyz, a flat box behind its hinge; `limits`: (angle, rate)."""
    size = (chord, span, thickness) if along_y else (chord, thickness, span)
    return Link(f'{name}_link', f'{name}_joint', 'base_link', xyz,
                visuals=(Visual('box', size, (-0.5 * chord, 0.0, 0.0), material='surface'),),
                kind='revolute', axis=axis, limit=float(limits[0]), rate=float(limits[1]),
                state=state)


def _box(size, xyz, material='hull'):
    return Visual('box', tuple(size), tuple(xyz), material=material)


# -- ROV (docs/rov.md) ---------------------------------------------------------------------------
ROV_FRAME = (1.0, 0.8, 0.5)    # [m] L x W x H, docs/rov.md#source-study (first of its two tables);
#                                centred on the CG [choice]: the params' sonar at +0.5 m ("the bow
#                                of the 1.0 m frame") and DVL at +0.25 m down ("under the frame")
ROV_DUCT = 0.2                 # [m] thruster duct length [choice, visual only]


def rov(p, sensors):
    links = []
    # thrusters at their positions in the params' thruster set
    # (docs/rov.md#layout-and-configuration-matrix); each link's x axis is the thruster's positive
    # thrust direction; ducts of each propeller's diameter (params: 0.15 m, momentum theory)
    thrusters = ThrusterSet(p['thrusters'])
    for name, position, direction, dynamics in zip(thrusters.names, thrusters.positions,
                                                   thrusters.axes, thrusters.dynamics):
        d = float(dynamics['propeller_diameter'])
        origin, axis = flu(position), flu(direction)
        rpy = (0.0, -math.asin(axis[2]), math.atan2(axis[1], axis[0]))
        duct = Visual('cylinder', (0.5 * d, ROV_DUCT), rpy=(0.0, 0.5 * math.pi, 0.0),
                      material='thruster')
        links.append(Link(f'thruster_{name[:2]}_link', f'thruster_{name[:2]}_joint', 'base_link',
                          origin, rpy, (duct,)))
    frame = _box(ROV_FRAME, (0.0, 0.0, 0.0), 'frame')
    return (frame,), links, 0.04


# -- Submarine (docs/submarine.md) ---------------------------------------------------------------
def _lever(moment, force, fallback):
    """x' = -M'/Z' of a surface's force (M = -x Z about y, FRD), or the fallback if Z' is 0."""
    return -moment / force if force else fallback


def submarine(p, sensors):
    length = float(p['length'])                              # l, params: 150 ft (substitute)
    c = p['coefficients']
    # hull: the cylinder of the boat's displaced volume m' l^3 / 2 (m = m' rho/2 l^3,
    # docs/submarine.md#scaling-of-the-primed-coefficients): D = l sqrt(2 m' / pi), 32 ft
    diameter = length * math.sqrt(2.0 * float(p['m_prime']) / math.pi)
    # surface positions from the coefficient set: the lever of each surface's force,
    # x' = -M'd/Z'd (planes), N'dr/Y'dr (rudder) (docs/submarine.md#hydrodynamic-force-terms):
    # stern planes -0.56 l, fairwater planes +0.27 l, rudder -0.48 l
    x_stern = _lever(c['Mds'], c['Zds'], -0.5) * length
    x_fair = _lever(c['Mdb'], c['Zdb'], 0.25) * length
    x_rudder = (c['Ndr'] / c['Ydr'] if c['Ydr'] else -0.5) * length
    # the hull ends at the stern planes [choice]: it spans [x_stern, x_stern + l]
    hull = Visual('cylinder', (0.5 * diameter, length), (x_stern + 0.5 * length, 0.0, 0.0),
                  (0.0, 0.5 * math.pi, 0.0))
    # sail over the fairwater planes: 0.1 l long, 0.05 l wide, 0.6 D high [choice, visual only]
    sail_h = 0.6 * diameter
    sail = _box((0.1 * length, 0.05 * length, sail_h), (x_fair, 0.0, 0.5 * (diameter + sail_h)))
    # surface chords 0.04 l (planes, rudder) and 0.03 l (fairwater), spans 1.6 D tip to tip
    # (stern planes, rudder) and 1.0 D across the sail [choice, visual only]
    # (0.4 % thick); the fairwater planes at 0.6 of the sail's height [choice, visual only];
    # angle and rate limits from the params (25 deg, 5 deg/s)
    t = 0.004 * length

    def limits(name):
        return p[name]['limit'], p[name]['rate']
    links = [
        _surface('stern_planes', (x_stern, 0.0, 0.0), PLANE_AXIS, limits('stern_planes'),
                 ('surfaces', 'stern_planes'), 0.04 * length, 1.6 * diameter, t, True),
        _surface('fairwater_planes', (x_fair, 0.0, 0.5 * diameter + 0.6 * sail_h), PLANE_AXIS,
                 limits('fairwater_planes'), ('surfaces', 'fairwater_planes'),
                 0.03 * length, 1.0 * diameter, t, True),
        _surface('rudder', (x_rudder, 0.0, 0.0), RUDDER_AXIS, limits('rudder'),
                 ('surfaces', 'rudder'), 0.04 * length, 1.6 * diameter, t, False),
    ]
    return (hull, sail), links, 0.02 * length


# -- Container ship (docs/ship.md) ---------------------------------------------------------------
SHIP_CG_FROM_AP = 101.16       # [m] docs/ship.md#parameters (rudder_lever row)
SHIP_RUDDER_HINGE = 0.367      # fraction of the mean chord from the leading edge, same row


def ship(p, sensors):
    length, breadth, draught = (float(p[k]) for k in ('length', 'breadth', 'draught'))
    # the 3-DOF model keeps the CG at the waterline (z = 0) [choice]; the hull spans L_pp from
    # the aft perpendicular, 101.16 m aft of the CG
    x_mid = 0.5 * length - SHIP_CG_FROM_AP
    under = _box((length, breadth, draught), (x_mid, 0.0, -0.5 * draught))
    # above water: the box whose side has the report's lateral windage area (S_w / L = 16.2 m)
    height = float(p['lateral_windage_area']) / length
    above = _box((length, breadth, height), (x_mid, 0.0, 0.5 * height), 'superstructure')
    # rudder: span sqrt(A aspect) = 9.11 m, mean chord A / span = 4.875 m (docs/ship.md#rudder),
    # stock at 36.7 % of the chord, its 50 % point rudder_lever aft of the CG; bottom at the
    # keel line [choice]
    area, aspect = float(p['rudder_area']), float(p['rudder_aspect_ratio'])
    span = math.sqrt(area * aspect)
    chord = area / span
    x_stock = -float(p['rudder_lever']) + (0.5 - SHIP_RUDDER_HINGE) * chord
    rudder = Link('rudder_link', 'rudder_joint', 'base_link', (x_stock, 0.0, -draught + 0.5 * span),
                  visuals=(_box((chord, 0.2 * chord, span),
                                ((SHIP_RUDDER_HINGE - 0.5) * chord, 0.0, 0.0), 'surface'),),
                  kind='revolute', axis=RUDDER_AXIS, limit=float(p['rudder_angle_max']),
                  rate=float(p['rudder_rate_max']), state=('surfaces', 'rudder'))
    # propeller disc (diameter 7.0 m, params): 0.3 D ahead of the rudder's leading edge, tips
    # 0.1 D above the keel line [choice, visual only]
    d = float(p['propeller_diameter'])
    disc = Visual('cylinder', (0.5 * d, 0.1 * d),
                  (x_stock + SHIP_RUDDER_HINGE * chord + 0.3 * d, 0.0, -draught + 0.6 * d),
                  (0.0, 0.5 * math.pi, 0.0), 'thruster')
    return (under, above, disc), [rudder], 0.02 * length


# -- Hydrofoil (docs/hydrofoil.md) ---------------------------------------------------------------
HYDROFOIL_LENGTH = to_si('115 ft')   # overall, and beam 32 ft: U.S. Navy DANFS entry for High
HYDROFOIL_BEAM = to_si('32 ft')      # Point (PCH-1), docs/frames-and-units.md#vessel-shapes
HYDROFOIL_KEEL = to_si('4 ft')       # keel below the CG, hull 12 ft high [choice, visual only]:
HYDROFOIL_DEPTH = to_si('12 ft')     # clear of the water at the foilborne height (11.5 ft)
FLAP_CHORD = 0.3                     # flap fraction of the panel chord [choice, visual only]


def hydrofoil(p, sensors):
    # the bow's x: the height sensor's arm (68 ft) [choice: the sensor at the bow]
    arms = [s.position[0] for s in sensors.values() if getattr(s, 'kind', '') == 'height']
    bow_x = arms[0] if arms else 0.5 * HYDROFOIL_LENGTH
    hull = _box((HYDROFOIL_LENGTH, HYDROFOIL_BEAM, HYDROFOIL_DEPTH),
                (bow_x - 0.5 * HYDROFOIL_LENGTH, 0.0, -HYDROFOIL_KEEL + 0.5 * HYDROFOIL_DEPTH))
    xf, zf, xa, za = (float(p[k]) for k in ('forward_x', 'forward_z', 'aft_x', 'aft_z'))
    y_strut, y_out = float(p['aft_strut_y']), float(p['aft_outboard_y'])
    # panel spans from the params: mid section between the aft struts (2 x 8 ft); outboard panels
    # from the strut out, centroid at 12.42 ft (span 2 (12.42 - 8) ft); chords = area / span; the
    # forward foil takes the mid section's chord [choice]
    mid_span, out_span = 2.0 * y_strut, 2.0 * (y_out - y_strut)
    mid_chord = float(p['aft_mid_area']) / mid_span
    out_chord = float(p['aft_outboard_area']) / out_span
    fwd_chord = mid_chord
    fwd_span = float(p['forward_area']) / fwd_chord
    panels = [('forward', (xf, 0.0, zf), fwd_chord, fwd_span),
              ('aft_mid', (xa, 0.0, za), mid_chord, mid_span),
              ('aft_port', (xa, -y_out, za), out_chord, out_span),
              ('aft_starboard', (xa, y_out, za), out_chord, out_span)]
    # flaps: +-5 deg (params); the rate limit of the optional servo (the listing has none)
    flap_limits = (p['flap_limit'], p['flap_rate_limit'])
    visuals, links = [hull], []
    for name, pos, chord, span in panels:
        x, y, z = flu(pos)
        # fixed part ahead of the flap's hinge, flap behind it (trailing edge at x - chord / 2)
        hinge = x - 0.5 * chord + FLAP_CHORD * chord
        fixed = (1.0 - FLAP_CHORD) * chord
        visuals.append(_box((fixed, span, 0.1 * chord), (hinge + 0.5 * fixed, y, z), 'foil'))
        links.append(_surface(f'flap_{name}', (hinge, y, z), PLANE_AXIS, flap_limits,
                              ('flaps', name), FLAP_CHORD * chord, span, 0.1 * chord, True))
    # struts (chord 4.25 ft, params; 10 % thick [choice]) from the keel to their foils
    chord = float(p['strut_chord'])
    for x, y, z in ((xf, 0.0, zf), (xa, -y_strut, za), (xa, y_strut, za)):
        height = z - HYDROFOIL_KEEL
        visuals.append(_box((chord, 0.1 * chord, height),
                            (x, -y, -(HYDROFOIL_KEEL + 0.5 * height)), 'foil'))
    return tuple(visuals), links, 0.02 * HYDROFOIL_LENGTH

