"""A vessel's frame tree (REP-105) and the transforms the plant broadcasts, from one list of
links, so that the URDF's links and the TF frames are equal by construction (no ROS).

    world -> <p>odom                 static identity, in a world of several vessels only
    <p>odom -> <p>odom_ned           static: ENU -> NED (the frame of `state`)
    <p>odom -> <p>base_link          /tf at the state rate, ground truth (publish_tf; the child's
                                     name is tf_child_frame)
    <p>base_link -> <p>base_link_frd static: FLU -> FRD (the body axes of `state`)
    <p>base_link -> <p><sensor frame> static: each sensor's lever arm, axes aligned with the body
    <p>base_link -> <p><part>_link   static (thrusters) or /tf at the state rate (movable surfaces,
                                     from the actuator state; also on joint_states)

<p> is the frame prefix: '' for a vessel alone, '<name>/' in a world of several
(docs/frames-and-units.md#tf-and-the-robot-description).
"""
import math

from .. import frames, registry
from ..models.equations import rotation_ned_from_body
from ..parameters import ParameterError
from .parts import Link, Visual, flu

WORLD_FRAME = 'world'
IDENTITY = (0.0, 0.0, 0.0, 1.0)
# odom (ENU) <- odom_ned: x_enu = y_ned, y_enu = x_ned, z_enu = -z_ned, a half turn about
# (1, 1, 0)/sqrt 2; base_link (FLU) <- base_link_frd: a half turn about x
ENU_FROM_NED = (math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0)
FLU_FROM_FRD = (1.0, 0.0, 0.0, 0.0)


def rotation_from_rpy(rpy):
    """URDF roll-pitch-yaw (fixed axes X, Y, Z) as a matrix: Rz(yaw) Ry(pitch) Rx(roll), the same
    ZYX composition as the marine Euler angles."""
    return rotation_ned_from_body(*rpy)


def quaternion_from_rpy(rpy):
    return tuple(float(v) for v in frames.quaternion_from_matrix(rotation_from_rpy(rpy)))


def _turned(q, axis, angle):
    """q (x, y, z, w) followed by a turn of `angle` about the unit vector `axis` of the turned
    frame: the Hamilton product q * (axis sin(angle/2), cos(angle/2)), scalar (every state
    sample), w >= 0."""
    s, c = math.sin(0.5 * angle), math.cos(0.5 * angle)
    x1, y1, z1, w1 = q
    x2, y2, z2, w2 = axis[0] * s, axis[1] * s, axis[2] * s, c
    out = (w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2, w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
           w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2, w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2)
    return out if out[3] >= 0.0 else tuple(-v for v in out)


def check_frame(name, value):
    """A TF frame name: not empty, no leading '/' (tf2 rejects it), no whitespace."""
    if not isinstance(value, str) or not value or value.startswith('/') or \
            any(c.isspace() for c in value):
        raise ParameterError(name, value, 'a frame name without a leading / or spaces')
    return value


class VesselFrames:
    def __init__(self, kind, model_params, sensors, prefix='', publish_tf=True,
                 tf_child_frame='base_link'):
        """`sensors`: {name: Sensor} (frame_id, position FRD); `prefix`: '' or 'name/'."""
        self.prefix = prefix
        self.publish_tf = publish_tf
        self.odom, self.odom_ned = prefix + 'odom', prefix + 'odom_ned'
        self.base = prefix + 'base_link'
        self.tf_child = prefix + check_frame('tf_child_frame', tf_child_frame)
        self.base_visuals, parts, marker = registry.part(kind, 'description')(
            model_params, sensors)
        frd = Link('base_link_frd', 'base_link_frd_joint', 'base_link', (0.0, 0.0, 0.0),
                   (math.pi, 0.0, 0.0))
        marker = Visual('box', (marker,) * 3, material='sensor')
        self.links = [frd] + self._sensor_links(sensors, {p.name for p in parts}, marker) + parts
        self.movable = [link for link in self.links if link.kind == 'revolute']
        self._movable_q = [quaternion_from_rpy(link.rpy) for link in self.movable]
        self.sensor_frames = {name: self.frame(s.frame_id) for name, s in sensors.items()}

    def frame(self, name):
        return self.prefix + name

    def _sensor_links(self, sensors, taken, marker):
        out, where = [], {}
        for name, s in sensors.items():
            frame = check_frame(f'sensors.{name}.frame_id', s.frame_id)
            xyz = flu(s.position)
            if frame == 'base_link' and not any(xyz):
                continue                            # a sensor at the reference point
            if frame in taken | {'base_link', 'base_link_frd', 'odom', 'odom_ned', WORLD_FRAME}:
                raise ParameterError(f'sensors.{name}.frame_id', frame,
                                     'a frame that is not a part of the vessel (or base_link '
                                     'at position [0, 0, 0])')
            if frame in where:
                other, at = where[frame]
                if at != xyz:
                    raise ParameterError(f'sensors.{name}.position', list(s.position),
                                         f'the position of sensor {other}, which shares frame '
                                         f'{frame}')
                continue
            where[frame] = (name, xyz)
            joint = (frame[:-5] if frame.endswith('_link') else frame) + '_joint'
            out.append(Link(frame, joint, 'base_link', xyz, visuals=(marker,)))
        return out

    # -- transforms: (parent, child, (x, y, z), (qx, qy, qz, qw)) -------------------------------
    def static_transforms(self):
        out = []
        if self.prefix:
            out.append((WORLD_FRAME, self.odom, (0.0, 0.0, 0.0), IDENTITY))
        out.append((self.odom, self.odom_ned, (0.0, 0.0, 0.0), ENU_FROM_NED))
        for link in self.links:
            if link.kind == 'fixed':
                out.append((self.frame(link.parent), self.frame(link.name), link.xyz,
                            quaternion_from_rpy(link.rpy)))
        return out

    def joint_positions(self, actuator_state):
        """[(prefixed joint name, position [rad])] of the movable surfaces."""
        return [(self.frame(link.joint), float(actuator_state[link.state[0]][link.state[1]]))
                for link in self.movable]

    def dynamic_transforms(self, x, positions):
        """The ground-truth pose (state x, NED/FRD) as odom -> tf_child_frame (if publish_tf),
        and the movable surfaces at their joint positions [(name, rad)]."""
        out = []
        if self.publish_tf:
            q = frames.enu_quaternion_from_marine(x[3], x[4], x[5])
            out.append((self.odom, self.tf_child, (x[1], x[0], -x[2]), q))
        for link, q0, (_, angle) in zip(self.movable, self._movable_q, positions):
            out.append((self.frame(link.parent), self.frame(link.name), link.xyz,
                        _turned(q0, link.axis, angle)))
        return out

    def robot_frames(self):
        """Every frame of the robot description: base_link and the links below it."""
        return [self.base] + [self.frame(link.name) for link in self.links]
