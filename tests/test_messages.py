"""A message inside one process (runtime/messages.py, runtime/bus.py): the object a reader in
the library loop gets is the one a DDS reader decodes from the bytes, for every message type the
reference scenarios record; and each reader gets an object of its own."""
import math

import numpy as np
import pytest
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import Range
from vessel_msgs.msg import ThrusterCommand

from library_runs import REFERENCE, library_bag
from vessel_sim.runtime.bus import MemoryBus
from vessel_sim.runtime.cdr import message_class
from vessel_sim.runtime.messages import Encoded


@pytest.fixture(scope='module')
def recorded(tmp_path_factory):
    """{type name: [CDR bytes]} of every reference scenario, a few seconds each."""
    out = {}
    for vessel, scenario in REFERENCE.items():
        bag = library_bag(tmp_path_factory.mktemp(vessel), scenario, 2)
        types = {name: t.type for name, t in bag.topics.items()}
        for _, topic, data in bag.messages():
            out.setdefault(types[topic], []).append(bytes(data))
    return out


def test_every_recorded_type_builds_what_dds_decodes(recorded):
    assert len(recorded) >= 15          # states, sensors, commands, TF, URDF, diagnostics
    for type_name, items in recorded.items():
        cls = message_class(type_name)
        for data in items[:50]:
            decoded = deserialize_message(data, cls)
            out = Encoded.of(decoded)
            assert out.data == data, type_name
            built = out.message()
            assert _same(built, decoded), type_name
            assert Encoded.of(built).data == data


def _same(a, b):
    """Equal values of equal types all the way down (NaN equal to NaN)."""
    if type(a) is not type(b):
        return False
    if hasattr(a, 'get_fields_and_field_types'):
        return all(_same(getattr(a, f), getattr(b, f)) for f in a.get_fields_and_field_types())
    if isinstance(a, np.ndarray):
        return a.dtype == b.dtype and np.array_equal(a, b, equal_nan=True)
    if isinstance(a, float):
        return a == b or (math.isnan(a) and math.isnan(b))
    if isinstance(a, list) or hasattr(a, 'typecode'):
        return getattr(a, 'typecode', None) == getattr(b, 'typecode', None) and \
            len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    return a == b


def test_float32_fields_arrive_rounded_as_from_the_wire():
    msg = Range(range=0.1, field_of_view=0.3, min_range=0.2, max_range=50.0, variance=1e-3)
    built = Encoded.of(msg).message()
    wire = deserialize_message(Encoded.of(msg).data, Range)
    assert built.range == wire.range != 0.1
    assert built == wire


class _Sink:
    def __init__(self):
        self.topics, self.written = {}, []

    def add_topic(self, name, type_name, qos):
        self.topics[name] = type_name

    def write(self, name, log_ns, data):
        self.written.append((name, log_ns, data))


def test_bus_records_bytes_and_gives_each_reader_its_own_object():
    sink = _Sink()
    bus = MemoryBus([sink])
    bus.topic('/rov/cmd/thrusters', ThrusterCommand, {'depth': 10})
    got = []
    bus.subscribe('/rov/cmd/thrusters', lambda topic, t, msg: got.append((topic, t, msg)))
    bus.subscribe('/rov/cmd/thrusters', lambda topic, t, msg: got.append((topic, t, msg)))
    msg = ThrusterCommand(thrust=[1.0, -2.0, math.pi, 0.0])
    msg.header.stamp.sec, msg.header.stamp.nanosec = 3, 500
    bus.publish('/rov/cmd/thrusters', Encoded.of(msg))
    assert sink.topics == {'/rov/cmd/thrusters': 'vessel_msgs/msg/ThrusterCommand'}
    assert sink.written == [('/rov/cmd/thrusters', 3_000_000_500, Encoded.of(msg).data)]
    (_, t1, a), (_, t2, b) = got
    assert t1 == t2 == 3_000_000_500
    assert a == b == msg and a is not b and a is not msg
    a.thrust[0] = 99.0                      # one reader's change is not another's
    assert b.thrust[0] == 1.0 and msg.thrust[0] == 1.0
