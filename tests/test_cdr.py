"""The one serializer of the emulator (vessel_sim/runtime/cdr.py): for every message type the
graph publishes, with random values, strings of every length mod 8, empty and full sequences,
its bytes decode in rclpy to the message they were made from, and the independent CDR
implementation of the rosbags library decodes them and encodes them again to the same bytes
(but for the padding to a multiple of 4 that DDS adds on the wire).
(rclpy.serialization itself leaves padding bytes uninitialised and pads after an empty trailing
sequence, so its output is not the reference.)"""
import random

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import TwistWithCovarianceStamped, Vector3Stamped, WrenchStamped
from nav_msgs.msg import Odometry
from rclpy.serialization import deserialize_message
from rosbags.typesys import Stores, get_types_from_msg, get_typestore
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import FluidPressure, Imu, JointState, NavSatFix, Range
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage
from vessel_msgs.msg import (ActuatorState, BallastCommand, ControlSurfaces, FoilFlaps,
                             LockstepAnnouncement, PropulsionCommand, ThrusterCommand, TrimStatus,
                             VesselState)

from vessel_sim import registry
from vessel_sim.bag.msgdefs import msg_text
from vessel_sim.runtime.cdr import encoder, serialize

TYPES = [Imu, Odometry, VesselState, ActuatorState, FluidPressure, TwistWithCovarianceStamped,
         Range, NavSatFix, Vector3Stamped, Clock, DiagnosticArray, WrenchStamped,
         ThrusterCommand, ControlSurfaces, FoilFlaps, BallastCommand, PropulsionCommand,
         TrimStatus, LockstepAnnouncement, TFMessage, JointState, String]
RANGES = {'b': (-128, 127), 'B': (0, 255), 'h': (-2**15, 2**15 - 1), 'H': (0, 2**16 - 1),
          'i': (-2**31, 2**31 - 1), 'I': (0, 2**32 - 1), 'q': (-2**63, 2**63 - 1),
          'Q': (0, 2**64 - 1)}
STORE = get_typestore(Stores.ROS2_JAZZY)
STORE.register({name: fields for cls in TYPES if cls.__module__.startswith('vessel_msgs')
                for name, fields in get_types_from_msg(
                    msg_text(f'vessel_msgs/msg/{cls.__name__}'),
                    f'vessel_msgs/msg/{cls.__name__}').items()})


def type_name(cls):
    return f'{cls.__module__.split(".")[0]}/msg/{cls.__name__}'


def random_values(enc, rng):
    out = []
    for kind, fmt, _ in enc.layout:
        if kind == 's':
            out.append(''.join(rng.choice('abcxyz_/') for _ in range(rng.randint(0, 13))))
        elif kind == 'qs':
            out.append([''.join('k' for _ in range(rng.randint(0, 9)))
                        for _ in range(rng.randint(0, 3))])
        elif kind == 'qm':
            out.append([random_values(fmt, rng) for _ in range(rng.randint(0, 3))])
        elif kind == 'q':
            out.append([scalar(fmt, rng) for _ in range(rng.randint(0, 4))])
        else:
            out.append(scalar(fmt, rng))
    return out


def scalar(fmt, rng):
    if fmt == 'c':
        return bytes([rng.randint(0, 255)])
    if fmt == '?':
        return rng.random() < 0.5
    if fmt in RANGES:
        return rng.randint(*RANGES[fmt])
    value = rng.uniform(-1e3, 1e3)
    return value if fmt == 'd' else float(np.float32(value))


def build(cls, values):
    """The rclpy message object holding `values` (the encoder's order)."""
    msg = cls()
    it = iter(values)

    def walk(m):
        for name, kind in type(m).get_fields_and_field_types().items():
            current = getattr(m, name)
            if hasattr(current, 'get_fields_and_field_types'):
                walk(current)
            elif kind.startswith('sequence<') and '/' in kind:
                item_cls = type(m).SLOT_TYPES[list(type(m).get_fields_and_field_types())
                                              .index(name)].value_type
                item_cls = getattr(__import__(f'{item_cls.namespaces[0]}.msg',
                                              fromlist=[item_cls.name]), item_cls.name)
                setattr(m, name, [build(item_cls, v) for v in next(it)])
            elif '[' in kind and not kind.startswith('sequence'):
                setattr(m, name, [next(it) for _ in range(len(current))])
            else:
                setattr(m, name, next(it))
    walk(msg)
    return msg


@pytest.mark.parametrize('cls', TYPES, ids=lambda c: c.__name__)
def test_bytes_equal_an_independent_serializer(cls):
    rng = random.Random(cls.__name__)
    enc = encoder(cls)
    name = type_name(cls)
    for _ in range(100):
        values = random_values(enc, rng)
        msg = build(cls, values)
        data = enc.encode(values)
        assert serialize(msg) == data
        assert deserialize_message(data, cls) == msg
        assert len(data) % 4 == 0               # as a reader gets it from DDS
        again = bytes(STORE.serialize_cdr(STORE.deserialize_cdr(data, name), name))
        assert again + b'\x00' * (-len(again) % 4) == data


@pytest.mark.parametrize('cls', TYPES, ids=lambda c: c.__name__)
def test_whole_message_packers_equal_the_field_by_field_encoding(cls):
    """An encoder packs a message of a shape it has seen (strings, sequence lengths) with one
    struct; a fresh encoder that keeps no shapes encodes field by field: the same bytes."""
    from vessel_sim.runtime.cdr import Encoder
    rng = random.Random('packers ' + cls.__name__)
    packed, plain = Encoder(cls), Encoder(cls, max_shapes=0)
    for _ in range(30):
        values = random_values(packed, rng)
        assert packed.encode(values) == packed.encode(values) == plain.encode(values)


@pytest.mark.parametrize('vessel', registry.names())
def test_actuator_state_from_a_model_equals_the_message_built_from_it(vessel):
    from vessel_sim.runtime import convert
    from vessel_sim.simulation import Simulation
    sim = Simulation.from_config(vessel, initial={'u': 2.0} if vessel == 'ship' else {})
    for _ in range(3):
        sim.step()
    fields = sim.model.actuator_state(sim.t, sim.x, sim.cmd, sim.env)
    msg = ActuatorState()
    msg.header.stamp.sec, msg.header.stamp.nanosec = 12, 345
    for key, value in fields.items():
        if isinstance(value, dict):
            for k, v in value.items():
                setattr(getattr(msg, key), k, v)
        else:
            setattr(msg, key, value)
    out = convert.actuator_state(12 * 10**9 + 345, fields)
    assert out.data == serialize(msg)
    assert deserialize_message(out.data, ActuatorState) == msg == out.message()
