"""The robot description without ROS (vessel_sim/description): the frame tree and transforms the
plant broadcasts, the URDF generated from the same links, the frame prefix of a world of
several vessels, and the names a user may choose
(docs/frames-and-units.md#tf-and-the-robot-description)."""
import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from nav_msgs.msg import Odometry
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import Imu
from tf2_msgs.msg import TFMessage

from rpy import rpy_matrix
from vessel_sim import registry
from vessel_sim import frames
from vessel_sim.description.tree import WORLD_FRAME
from vessel_sim.description.urdf import robot_description
from vessel_sim.models.base import ParameterError
from vessel_sim.param_reader import ParamReader
from vessel_sim.runtime.vessel import VesselPlant

VESSELS = registry.names()
# [deg] each movable surface's travel, as the vessels' docs give it
LIMITS = {'submarine': {'stern_planes_joint': 25.0, 'fairwater_planes_joint': 25.0,
                        'rudder_joint': 25.0},
          'ship': {'rudder_joint': 35.0},
          'hydrofoil': {f'flap_{n}_joint': 5.0 for n in ('forward', 'aft_mid', 'aft_port',
                                                         'aft_starboard')}}
FT = 0.3048


def plant(kind, name=None, shared=False, **params):
    """A VesselPlant whose publications are collected in plant.sent [(topic, bytes)]."""
    sent = []
    p = ParamReader({'vessel': kind, **params})
    out = VesselPlant.from_params(p, name or '/' + kind, lambda t, out: sent.append((t, out.data)),
                                  lambda level, text: None, shared=shared)
    p.finish()
    out.sent = sent
    return out


def statics(tree):
    return {(a, b): (np.array(xyz), frames.matrix_from_quaternion(q))
            for a, b, xyz, q in tree.static_transforms()}


@pytest.mark.parametrize('kind, frame, xyz', [
    ('hydrofoil', 'height_sensor_link', (68.0 * FT, 0.0, 0.0)),   # LXH, docs/hydrofoil.md
    ('rov', 'dvl_link', (0.0, 0.0, -0.25)),                        # 0.25 m below the CG (FRD +z)
    ('rov', 'sonar_link', (0.5, 0.0, 0.0)),
    ('ship', 'anemometer_link', (0.0, 0.0, 40.0)),                 # mast head 40 m above the CG
    ('submarine', 'imu_link', (0.0, 0.0, 0.0)),
])
def test_sensor_frames_sit_at_their_lever_arms_with_the_body_axes(kind, frame, xyz):
    t, R = statics(plant(kind).frames)['base_link', frame]
    np.testing.assert_allclose(t, xyz, atol=1e-12)
    np.testing.assert_allclose(R, np.eye(3), atol=1e-15)


@pytest.mark.parametrize('kind', VESSELS)
def test_ned_and_frd_frames_are_the_marine_conventions(kind):
    s = statics(plant(kind).frames)
    v = np.array([1.0, 2.0, 3.0])
    t, R = s['odom', 'odom_ned']
    np.testing.assert_allclose(R @ v, frames.ned_to_enu(v), atol=1e-15)
    assert not t.any()
    t, R = s['base_link', 'base_link_frd']
    np.testing.assert_allclose(R @ v, frames.frd_to_flu(v), atol=1e-15)


def test_ground_truth_transform_is_the_body_pose_in_enu():
    tree = plant('rov').frames
    rng = np.random.default_rng(4)
    for _ in range(50):
        x = np.zeros(16)
        x[0:3] = rng.uniform(-50.0, 50.0, 3)
        x[3:5] = rng.uniform(-1.2, 1.2, 2)
        x[5] = rng.uniform(0.0, 2.0 * math.pi)
        (parent, child, xyz, q), = tree.dynamic_transforms(x, [])
        assert (parent, child) == ('odom', 'base_link')
        np.testing.assert_allclose(xyz, frames.ned_to_enu(x[0:3]), atol=1e-12)
        np.testing.assert_allclose(frames.matrix_from_quaternion(q),
                                   frames.rotation_enu_from_flu(*x[3:6]), atol=1e-12)


@pytest.mark.parametrize('kind, joint, direction', [
    ('ship', 'rudder_joint', (0.0, -1.0, 0.0)),          # bow to starboard: trailing edge to stbd
    ('submarine', 'rudder_joint', (0.0, -1.0, 0.0)),
    ('submarine', 'stern_planes_joint', (0.0, 0.0, -1.0)),     # trailing edge down
    ('submarine', 'fairwater_planes_joint', (0.0, 0.0, -1.0)),
    ('hydrofoil', 'flap_aft_port_joint', (0.0, 0.0, -1.0)),
])
def test_a_positive_surface_moves_its_trailing_edge_as_the_command_convention(kind, joint,
                                                                           direction):
    tree = plant(kind).frames
    positions = [(j, 0.1 if j == joint else 0.0) for j, _ in
                 tree.joint_positions({'surfaces': {k: 0.0 for k in
                                                    ('rudder', 'stern_planes', 'fairwater_planes')},
                                       'flaps': {k: 0.0 for k in ('forward', 'aft_mid',
                                                                  'aft_port', 'aft_starboard')}})]
    moved = {b: (np.array(t), frames.matrix_from_quaternion(q))
             for a, b, t, q in tree.dynamic_transforms(np.zeros(20), positions)[1:]}
    link = joint.replace('_joint', '_link')
    t, R = moved[link]
    trailing = R @ [-1.0, 0.0, 0.0]           # a point aft of the hinge, in base_link
    np.testing.assert_allclose(trailing - [-math.cos(0.1), 0.0, 0.0],
                               np.array(direction) * math.sin(0.1), atol=1e-12)
    for other, (_, R_other) in moved.items():
        if other != link:
            np.testing.assert_allclose(R_other, np.eye(3), atol=1e-15)


@pytest.mark.parametrize('kind', VESSELS)
def test_urdf_links_are_the_tf_frames_and_its_joints_the_transforms(kind):
    p = plant(kind)
    tree = p.frames
    robot = ET.fromstring(robot_description(tree, kind))
    links = [link.get('name') for link in robot.findall('link')]
    assert sorted(links) == sorted(tree.robot_frames())
    children = {j.find('child').get('link') for j in robot.findall('joint')}
    assert set(links) - children == {'base_link'}          # one root
    s = statics(tree)
    revolute = {}
    for j in robot.findall('joint'):
        parent, child = j.find('parent').get('link'), j.find('child').get('link')
        origin = j.find('origin')
        xyz = [float(v) for v in origin.get('xyz').split()]
        R = rpy_matrix([float(v) for v in origin.get('rpy').split()])
        if j.get('type') == 'fixed':
            t, R_tf = s[parent, child]
            np.testing.assert_allclose(xyz, t, atol=1e-12)
            np.testing.assert_allclose(R, R_tf, atol=1e-12)
        else:
            assert j.get('type') == 'revolute'
            revolute[j.get('name')] = float(j.find('limit').get('upper'))
    assert sorted(revolute) == sorted(n for n, _ in tree.joint_positions(
        p.sim.model.actuator_state(p.sim.x, p.sim.cmd)))
    limits = LIMITS.get(kind, {})       # a vessel of fixed parts only: none
    assert revolute == pytest.approx({k: math.radians(v) for k, v in limits.items()})


def _boxes(tree, link_name=None):
    link = next(link for link in tree.links if link.name == link_name) if link_name else None
    return [v.size for v in (link.visuals if link else tree.base_visuals)]


def test_shapes_have_the_vessels_dimensions():
    # ROV frame 1.0 x 0.8 x 0.5 m (docs/rov.md#source-study)
    assert _boxes(plant('rov').frames)[0] == (1.0, 0.8, 0.5)
    # ship: L_pp x B x T (210, 30.5, 10.62 m); rudder chord 4.875 m (docs/ship.md#parameters;
    # to the rounding of 44.4 m^2 and aspect ratio 1.87) and span 9.11 m
    ship = plant('ship').frames
    assert _boxes(ship)[0] == pytest.approx((210.0, 30.5, 10.62))
    chord, _, span = _boxes(ship, 'rudder_link')[0]
    assert chord == pytest.approx(4.875, abs=3e-3) and span == pytest.approx(9.11, abs=5e-3)
    # submarine: 150 ft long, the cylinder of its displaced volume 32.0 ft across (m' 0.0713)
    radius, length = _boxes(plant('submarine').frames)[0]
    assert length == pytest.approx(150 * FT) and 2 * radius == pytest.approx(31.97 * FT, rel=1e-3)
    # hydrofoil: 115 ft x 32 ft hull, bow at the height sensor 68 ft forward of the CG
    foil = plant('hydrofoil').frames
    hull = foil.base_visuals[0]
    assert hull.size[:2] == pytest.approx((115 * FT, 32 * FT))
    assert hull.xyz[0] + 0.5 * hull.size[0] == pytest.approx(68 * FT)


def test_a_world_of_several_prefixes_every_frame_under_one_world_frame():
    p = plant('rov', name='/rov1', shared=True)
    tree = p.frames
    assert all(f.startswith('rov1/') for f in tree.robot_frames())
    t, R = statics(tree)[WORLD_FRAME, 'rov1/odom']
    assert not t.any() and np.array_equal(R, np.eye(3))
    p.publish_step()
    sent = dict(p.sent)
    imu = deserialize_message(sent['imu/data'], Imu)
    odom = deserialize_message(sent['odom'], Odometry)
    assert imu.header.frame_id == 'rov1/imu_link'
    assert (odom.header.frame_id, odom.child_frame_id) == ('rov1/odom', 'rov1/base_link')
    # alone, the same vessel keeps the plain names
    assert plant('rov', name='/rov1').frames.robot_frames()[0] == 'base_link'


def test_publish_tf_off_and_a_renamed_child_frame():
    # off: the ROV (no movable surface) publishes no /tf; the submarine only its surfaces
    assert '/tf' not in dict(plant('rov', publish_tf=False).topics)
    sub = plant('submarine', publish_tf=False)
    sub.publish_step()
    tf = deserialize_message(dict(sub.sent)['/tf'], TFMessage)
    assert {t.header.frame_id for t in tf.transforms} == {'base_link'}
    # renamed: ground truth as odom -> base_link_truth, on /tf and in odom
    rov = plant('rov', tf_child_frame='base_link_truth')
    rov.publish_step()
    sent = dict(rov.sent)
    tf = deserialize_message(sent['/tf'], TFMessage)
    assert [(t.header.frame_id, t.child_frame_id) for t in tf.transforms] == \
        [('odom', 'base_link_truth')]
    assert deserialize_message(sent['odom'], Odometry).child_frame_id == 'base_link_truth'


@pytest.mark.parametrize('kind, params, name', [
    ('rov', {'sensors.imu.frame_id': 'dvl_link'}, 'sensors.dvl.position'),
    ('submarine', {'sensors.imu.frame_id': 'rudder_link'}, 'sensors.imu.frame_id'),
    ('rov', {'sensors.range.frame_id': '/sonar'}, 'sensors.range.frame_id'),
    ('rov', {'tf_child_frame': 'base link'}, 'tf_child_frame'),
    ('rov', {'frame_prefix': 'rov2'}, 'frame_prefix'),
])
def test_frame_names_that_cannot_work_are_named(kind, params, name):
    with pytest.raises(ParameterError) as e:
        plant(kind, **params)
    assert e.value.name == name
