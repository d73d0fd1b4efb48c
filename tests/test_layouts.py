"""The Foxglove layout of each vessel (ros_ws/src/vessel_sim/layouts/<vessel>.json, README
"Foxglove layouts") names only what the bag of that vessel's reference scenario holds: every
Plot path resolves to a number in a recorded message, the 3D panel's model topic carries a URDF
and its frames are recorded TF frames, the diagnostics panel reads a DiagnosticArray topic; and
the layout tree and the panel configurations match."""
import json
import os
import re
import xml.etree.ElementTree as ET

import pytest

from graph import ROOT
from library_runs import REFERENCE, decoded, library_bag
from vessel_sim import registry

LAYOUTS = os.path.join(ROOT, 'ros_ws', 'src', 'vessel_sim', 'layouts')
# FoxQL scalar functions a path may end with (docs.foxglove.dev, "FoxQL", functions)
FUNCTIONS = {'abs', 'acos', 'asin', 'atan', 'ceil', 'cos', 'degrees', 'log', 'log1p', 'log2',
             'log10', 'negative', 'radians', 'round', 'sign', 'sin', 'sqrt', 'tan', 'trunc'}
FIELD = re.compile(r'^([A-Za-z_]\w*)((?:\[-?\d+\])*)$')


@pytest.fixture(scope='module')
def bags(tmp_path_factory):
    cache = {}

    def bag(vessel):
        if vessel not in cache:
            b = library_bag(tmp_path_factory.mktemp(vessel), REFERENCE[vessel], 3.0)
            cache[vessel] = b, decoded(b)
        return cache[vessel]
    return bag


def resolve(path, msgs):
    """The value a Plot path gives on the last recorded message of its topic."""
    parts = path.split('.')
    while parts[-1].startswith('@'):
        assert parts.pop()[1:] in FUNCTIONS, path
    topic, fields = parts[0], parts[1:]
    assert msgs.get(topic), f'{path}: no messages on {topic}'
    value = msgs[topic][-1][1]
    for field in fields:
        m = FIELD.match(field)
        assert m, f'{path}: {field!r} is not a field'
        assert hasattr(value, m.group(1)) and not m.group(1).startswith('_'), \
            f'{path}: {type(value).__name__} has no field {m.group(1)}'
        value = getattr(value, m.group(1))
        for index in re.findall(r'-?\d+', m.group(2)):
            value = value[int(index)]
    return value


def panels(tree):
    if isinstance(tree, str):
        return [tree]
    return panels(tree['first']) + panels(tree['second'])


def tf_frames(msgs):
    out = set()
    for topic in ('/tf', '/tf_static'):
        for _, m in msgs[topic]:
            out |= {t.header.frame_id for t in m.transforms} | \
                {t.child_frame_id for t in m.transforms}
    return out


@pytest.mark.parametrize('vessel', [n for n, m in registry.vessels().items() if m.layout])
def test_layout_names_only_what_the_reference_bag_holds(bags, vessel):
    with open(registry.path_of(registry.vessel(vessel).layout, LAYOUTS)) as f:
        layout = json.load(f)
    bag, msgs = bags(vessel)
    config = layout['configById']
    assert sorted(panels(layout['layout'])) == sorted(config)
    kinds = {pid.split('!')[0] for pid in config}
    assert {'3D', 'Plot', 'DiagnosticSummary'} <= kinds
    frames = tf_frames(msgs)
    plotted = 0
    for pid, panel in config.items():
        kind = pid.split('!')[0]
        if kind == 'Plot':
            for series in panel['paths']:
                value = resolve(series['value'], msgs)
                assert isinstance(value, (int, float)), (series['value'], value)
                plotted += 1
        elif kind == '3D':
            assert panel['followTf'] in frames
            for topic in panel['topics']:
                assert topic in bag.topics, topic
            layers = panel['layers'].values()
            urdf, = [x for x in layers if x['layerId'] == 'foxglove.Urdf']
            assert urdf['sourceType'] == 'topic'
            assert bag.topics[urdf['topic']].type == 'std_msgs/msg/String'
            robot = ET.fromstring(msgs[urdf['topic']][0][1].data)
            assert {link.get('name') for link in robot.findall('link')} <= frames
            for grid in (x for x in layers if x['layerId'] == 'foxglove.Grid'):
                assert grid['frameId'] in frames
        elif kind == 'DiagnosticSummary':
            assert bag.topics[panel['topicToRender']].type == \
                'diagnostic_msgs/msg/DiagnosticArray'
        else:
            pytest.fail(f'{pid}: a panel the test does not check')
    assert plotted >= 6
