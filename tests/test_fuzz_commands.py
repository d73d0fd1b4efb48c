"""Fuzzed commands: random and malformed messages on every command topic of every vessel.

One plant per vessel (separate namespaces, one graph, realtime). For a few seconds each topic
gets a seeded random mix of in-range, huge (clamped), non-finite, wrong-length, bad-enum and
out-of-order (stamped before the command in force) messages. The plants must keep running with
a finite state, and /diagnostics must count exactly the messages that had to be rejected.
Invalid parameter files end the plant with one line and exit code 2 (unknown vessel names:
test_plant_node.py).
"""
import math
import os
import subprocess

import numpy as np
import pytest
from builtin_interfaces.msg import Time
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from vessel_msgs.msg import PropulsionCommand, VesselState

from graph import ROOT, RosGraph
from vessel_sim import registry
from vessel_sim.runtime.vessel import COMMAND_TOPICS
from vessel_sim.tools.ros2run import executable_path

VESSELS = registry.names()
QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                 history=HistoryPolicy.KEEP_LAST)
MODE_OF_FIELD = {'shaft_speed': PropulsionCommand.SHAFT_SPEED,
                 'engine_order': PropulsionCommand.ENGINE_ORDER,
                 'speed': PropulsionCommand.SPEED}
BAD_NUMBERS = (math.nan, math.inf, -math.inf)
ATTR_FIELD = {    # message attribute -> model command field
    'cmd/control_surfaces': {'rudder': 'rudder', 'stern_planes': 'stern_planes',
                             'fairwater_planes': 'fairwater_planes'},
    'cmd/foils': {'forward': 'flap_forward', 'aft_mid': 'flap_aft_mid',
                  'aft_port': 'flap_aft_port', 'aft_starboard': 'flap_aft_starboard'},
}


def command_fields(vessel):
    from vessel_sim.simulation import Simulation
    return Simulation.from_config(vessel, seed=0).model.command_fields


def fuzz_message(topic, fields, rng):
    """(message, True if the plant must reject it). Floats of the vessel's fields only decide."""
    msg_type, names, _ = COMMAND_TOPICS[topic]
    msg = msg_type()
    kind = rng.choice(['random', 'huge', 'nonfinite', 'old_stamp', 'future', 'special'])
    float_attrs = [a for a, t in msg_type.get_fields_and_field_types().items() if t == 'double']

    def value():
        return float(rng.uniform(-2.0, 2.0) * 10.0 ** rng.integers(-3, 4)) if kind != 'huge' \
            else float(rng.choice([1e300, -1e300, 1e12, -1e12]))
    for a in float_attrs:
        setattr(msg, a, value())
    if topic == 'cmd/thrusters':
        msg.thrust = [value() for _ in range(fields['thrusters'].size)]
    if topic == 'cmd/propulsion':
        own = [f for f in names if f in fields][0]
        msg.mode = MODE_OF_FIELD[own]
    if topic == 'cmd/ballast':
        msg.lineup = int(rng.integers(0, 5))
    if kind == 'future':
        msg.header.stamp = Time(sec=int(rng.integers(1, 3)) + 1000)   # far ahead: held
        return msg, False
    if kind == 'old_stamp':
        msg.header.stamp = Time(sec=0, nanosec=1)        # older than the command in force
        return msg, True
    if kind == 'nonfinite':
        bad = float(rng.choice(BAD_NUMBERS))
        for a in float_attrs:
            setattr(msg, a, bad)
        if topic == 'cmd/thrusters':
            msg.thrust = [bad] * fields['thrusters'].size
        return msg, True
    if kind == 'special':
        if topic == 'cmd/thrusters':      # wrong array length
            msg.thrust = [1.0] * int(rng.choice([0, 1, 3, 5, 64]))
        elif topic == 'cmd/ballast':      # no such line-up
            msg.lineup = int(rng.integers(5, 256))
        elif topic == 'cmd/propulsion':   # no such mode
            msg.mode = int(rng.integers(3, 256))
        else:                             # one of the vessel's fields non-finite
            attr = [a for a, f in ATTR_FIELD[topic].items() if f in fields][0]
            setattr(msg, attr, math.nan)
        return msg, True
    return msg, False                     # random or huge: in force, clamped if needed


def finite(msg):
    for name, kind in msg.get_fields_and_field_types().items():
        v = getattr(msg, name)
        if kind in ('double', 'float') and not math.isfinite(v):
            return False
    return True


def test_fuzzed_commands_never_crash_the_plant_and_are_counted(ros_graph):
    rng = np.random.default_rng(20261214)
    node = ros_graph.probe()
    diags = ros_graph.collect(DiagnosticArray, '/diagnostics', 5000)
    states = {v: ros_graph.collect(VesselState, f'/{v}/state', 5000) for v in VESSELS}
    plants, pubs, fields = {}, {}, {}
    for v in VESSELS:
        fields[v] = command_fields(v)
        plants[v] = ros_graph.start('vessel_sim', 'plant', ns=f'/{v}', name=f'plant_{v}',
                                    params={'vessel': v, 'mode': 'realtime', 'rate': 1.0,
                                            'state_rate': 10.0})
        for topic, (msg_type, names, _) in COMMAND_TOPICS.items():
            if any(n in fields[v] for n in names):
                pubs[v, topic] = node.create_publisher(msg_type, f'/{v}/{topic}', QOS)
    assert ros_graph.spin_until(lambda: all(p.get_subscription_count() > 0
                                            for p in pubs.values()), 60.0), \
        {k: ros_graph.output(plants[k[0]])[-800:] for k, p in pubs.items()
         if p.get_subscription_count() == 0}
    ros_graph.spin_until(lambda: False, 1.0)   # let every match settle on both sides
    for (v, topic), pub in pubs.items():       # a valid command first: something in force
        pub.publish(COMMAND_TOPICS[topic][0]())
    ros_graph.spin_until(lambda: False, 0.5)
    expected = {key: 0 for key in pubs}
    sent = 0
    for _ in range(40):
        for (v, topic), pub in pubs.items():
            msg, rejected = fuzz_message(topic, fields[v], rng)
            pub.publish(msg)
            expected[v, topic] += rejected
            sent += 1
        ros_graph.spin_until(lambda: False, 0.05)
    ros_graph.spin_until(lambda: False, 2.5)   # > 1 s sim: the periodic /diagnostics follows

    assert all(p.poll() is None for p in plants.values()), \
        {v: ros_graph.output(p)[-1500:] for v, p in plants.items() if p.poll() is not None}
    for v in VESSELS:
        assert states[v] and all(finite(m) for _, m in states[v]), v
    counts = {}
    for _, d in diags:
        for s in d.status:
            ns, _, name = s.name.partition('/plant: rejected ')
            if name:
                counts[ns.strip('/'), name] = int(s.values[0].value)
    assert all(expected.values()) and counts == expected, (sent, expected)
    for p in plants.values():
        assert ros_graph.stop(p) == 0, ros_graph.output(p)[-1500:]


@pytest.mark.parametrize('text, needle', [
    ('model: {mass: [1, 2\n', "'params_file'"),                 # not YAML
    ('- 1\n- 2\n', 'expected a mapping'),                      # not a mapping
    (None, "'model.inertia_surge' = 'heavy'"),                 # a value of the wrong kind
])
def test_invalid_parameter_file_exits_with_one_line(text, needle, tmp_path):
    path = tmp_path / 'rov.yaml'
    if text is None:
        src = os.path.join(ROOT, 'ros_ws', 'src', 'vessel_sim', 'params', 'rov.yaml')
        with open(src) as f:
            lines = f.read().splitlines()
        lines = [('  inertia_surge: heavy' if ln.startswith('  inertia_surge:') else ln)
                 for ln in lines]
        assert '  inertia_surge: heavy' in lines
        text = '\n'.join(lines) + '\n'
    path.write_text(text)
    proc = subprocess.run([executable_path('vessel_sim', 'plant'), '--ros-args',
                           '-p', 'vessel:=rov', '-p', f'params_file:={path}'],
                          env=RosGraph(tmp_path).env, capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and needle in lines[0], proc.stderr
