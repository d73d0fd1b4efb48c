"""The recorded frame tree (REP-105, docs/frames-and-units.md#tf-and-the-robot-description): in
a short run of each vessel's reference scenario and of a world of two vessels, every frame a
message names leads to its vessel's odom through the recorded /tf and /tf_static, which form one
tree; the robot description's links are the frames at and below base_link, its fixed joints the
static transforms and its movable joints what joint_states and /tf carry; the static topics are
transient local and logged at t = 0. The graph records these topics with the bytes the library
loop writes."""
import os
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from graph import ROOT, RosGraph
from library_runs import REFERENCE, decoded, library_bag
from rpy import rpy_matrix
from vessel_sim import frames
from vessel_sim.bag.payloads import differences, payloads
from vessel_sim.bag.reader import Bag
from vessel_sim.description.tree import WORLD_FRAME

CASES = {**{v: (s, 3.0) for v, s in REFERENCE.items()},
         'two_vessels': ('mixed_ship_passes_rov', 3.0)}
VESSELS = {'two_vessels': ('ship', 'rov')}      # else the one vessel, named as its kind
# headed messages of no frame: actuator positions, joint angles, conditions, commands to surfaces,
# scalar setpoints
FRAMELESS = {'ActuatorState', 'JointState', 'DiagnosticArray', 'ControlSurfaces', 'FoilFlaps',
             'BallastCommand', 'PropulsionCommand', 'DepthPitchSetpoint', 'HeadingSetpoint',
             'HeightPitchRollSetpoint', 'TrimStatus'}


@pytest.fixture(scope='module')
def runs(tmp_path_factory):
    cache = {}

    def run(case):
        if case not in cache:
            scenario, duration = CASES[case]
            bag = library_bag(tmp_path_factory.mktemp(case), scenario, duration)
            cache[case] = bag, decoded(bag)
        return cache[case]
    return run


def tf_parents(msgs):
    """{child: (parent, [transforms])} from /tf and /tf_static; a child with two parents fails."""
    out = {}
    for topic in ('/tf', '/tf_static'):
        for _, m in msgs.get(topic, []):
            for tr in m.transforms:
                parent = tr.header.frame_id
                known = out.setdefault(tr.child_frame_id, (parent, []))
                assert known[0] == parent, (tr.child_frame_id, known[0], parent)
                known[1].append((topic, tr))
    return out


def chain(frame, parents):
    out = [frame]
    while out[-1] in parents:
        out.append(parents[out[-1]][0])
        assert len(out) < 50, out                    # no cycle
    return out


def prefix(case, ns):
    return f'{ns}/' if case in VESSELS else ''


@pytest.mark.parametrize('case', CASES)
def test_every_frame_a_message_names_leads_to_its_odom(runs, case):
    _, msgs = runs(case)
    parents = tf_parents(msgs)
    named = set()
    for topic, items in msgs.items():
        ns = topic.strip('/').split('/')[0]
        if topic in ('/tf', '/tf_static'):
            continue
        for _, m in items:
            header = getattr(m, 'header', None)
            ids = [header.frame_id] if header is not None else []
            ids += [m.child_frame_id] if hasattr(m, 'child_frame_id') else []
            for frame in filter(None, ids):
                named.add(topic)
                path = chain(frame, parents)
                assert prefix(case, ns) + 'odom' in path, (topic, frame, path)
                assert path[-1] == (WORLD_FRAME if case in VESSELS else 'odom'), path
    for ns in VESSELS.get(case, (case,)):      # the plant's, each sensor's, the setpoints'
        assert {f'/{ns}/{t}' for t in ('odom', 'state', 'imu/data')} <= named
    if case in VESSELS:                        # and the controllers' and allocators'
        assert {'/rov/cmd/wrench', '/rov/cmd/thrusters', '/rov/cmd/wrench_achieved'} <= named
    # every other message with a header names a frame, unless it holds no spatial quantity
    unnamed = {topic for topic, items in msgs.items() if topic not in named and items
               and hasattr(items[0][1], 'header')
               and type(items[0][1]).__name__ not in FRAMELESS}
    assert not unnamed, sorted(unnamed)


def _urdf(msgs, ns):
    (t, m), = msgs[f'/{ns}/robot_description']
    return ET.fromstring(m.data)


@pytest.mark.parametrize('case', CASES)
def test_robot_description_is_the_recorded_tree_below_base_link(runs, case):
    _, msgs = runs(case)
    parents = tf_parents(msgs)
    for ns in VESSELS.get(case, (case,)):
        base = prefix(case, ns) + 'base_link'
        robot = _urdf(msgs, ns)
        below = {f for f in parents if base in chain(f, parents)[1:]}
        assert {link.get('name') for link in robot.findall('link')} == below | {base}
        revolute = []
        for j in robot.findall('joint'):
            child = j.find('child').get('link')
            parent, transforms = parents[child]
            assert parent == j.find('parent').get('link')
            origin = j.find('origin')
            xyz = [float(v) for v in origin.get('xyz').split()]
            R = rpy_matrix([float(v) for v in origin.get('rpy').split()])
            topic, tr = transforms[0]
            t = tr.transform.translation
            np.testing.assert_allclose([t.x, t.y, t.z], xyz, atol=1e-12)
            if j.get('type') == 'fixed':
                assert {topic for topic, _ in transforms} == {'/tf_static'}
                q = tr.transform.rotation
                np.testing.assert_allclose(frames.matrix_from_quaternion([q.x, q.y, q.z, q.w]),
                                           R, atol=1e-12)
            else:
                assert {topic for topic, _ in transforms} == {'/tf'}
                revolute.append(j.get('name'))
        # joint_states: the movable joints at the actuators' angles, at every state sample
        states = msgs.get(f'/{ns}/joint_states', [])
        actuators = msgs[f'/{ns}/actuators']
        if not revolute:
            assert not states
            continue
        assert len(states) == len(actuators)
        for (t, js), (ta, act) in zip(states, actuators):
            assert t == ta and list(js.name) == revolute
            section = act.flaps if 'flap' in revolute[0] else act.surfaces
            expected = [getattr(section, n[len(prefix(case, ns)):-len('_joint')].replace(
                'flap_', '')) for n in js.name]
            assert list(js.position) == expected


@pytest.mark.parametrize('case', CASES)
def test_static_topics_are_latched_and_logged_at_zero(runs, case):
    bag, msgs = runs(case)
    vessels = VESSELS.get(case, (case,))
    for topic in ['/tf_static'] + [f'/{ns}/robot_description' for ns in vessels]:
        assert {q['durability'] for q in bag.topics[topic].qos} == {'transient_local'}, topic
    assert [t for t, _ in msgs['/tf_static']] == [0] * len(vessels)
    for ns in vessels:
        assert [t for t, _ in msgs[f'/{ns}/robot_description']] == [0]
    # /tf is logged at its transforms' stamp, whatever /clock the recorder has seen
    for t, m in msgs['/tf']:
        assert {s.header.stamp.sec * 10 ** 9 + s.header.stamp.nanosec
                for s in m.transforms} == {t}


def test_the_graph_records_the_new_topics_as_the_library(tmp_path):
    """One world of two vessels (prefixed frames, a movable rudder) through the whole ROS graph;
    the topics this change added, and those whose frame names it changed, are byte for byte the
    library loop's (the general comparison of every topic is test_determinism's)."""
    sets = ['duration=3', 'vessels.0.plots=null', 'vessels.1.metrics=null',
            'vessels.1.plots=null']
    out = tmp_path / 'graph'
    args = [os.path.join(ROOT, 'scripts', 'run'), 'mixed_ship_passes_rov', '--out', str(out)]
    for s in sets:
        args += ['--set', s]
    proc = subprocess.run(args, env=RosGraph(tmp_path).env, capture_output=True, text=True,
                          timeout=240)
    assert proc.returncode == 0, proc.stderr[-2000:]
    lib = library_bag(tmp_path / 'library', 'mixed_ship_passes_rov', 3.0)
    topics = {'/tf', '/tf_static', '/rov/robot_description', '/ship/robot_description',
              '/ship/joint_states', '/rov/odom', '/ship/odom', '/rov/state', '/rov/imu/data',
              '/ship/wind'}
    graph, library = payloads(out / 'bag'), payloads(lib.path)
    assert topics <= set(graph)
    assert differences({t: graph[t] for t in topics}, {t: library[t] for t in topics}) == {}
    assert Bag(out / 'bag').topics['/tf'].type_hash == \
        'RIHS01_e369d0f05a23ae52508854b66f6aa0437f3449d652e8cbf22d5abe85d020f087'
