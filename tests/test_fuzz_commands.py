"""Fuzzed commands: random and malformed messages on every command topic of every vessel.

Every vessel's plant in one world, in this process (VesselPlant on the tick engine, as the plant
node and the library loop run it; the node's own handling of a bad command over DDS:
test_plant_node.py). For a few seconds of simulated time each topic gets a seeded random mix of
in-range, huge (clamped), non-finite, wrong-length, bad-enum and out-of-order (stamped before
the command in force) messages. The plants must keep stepping with a finite state, and
/diagnostics must count exactly the messages that had to be rejected.
"""
import math

import numpy as np
from builtin_interfaces.msg import Time
from vessel_msgs.msg import PropulsionCommand

from plant_loop import plant, run
from vessel_sim import registry
from vessel_sim.runtime.vessel import COMMAND_TOPICS

VESSELS = registry.names()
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


def valid_message(topic, fields):
    """The message type's defaults, with one thrust per thruster of the vessel."""
    msg = COMMAND_TOPICS[topic][0]()
    if topic == 'cmd/thrusters':
        msg.thrust = [0.0] * fields['thrusters'].size
    return msg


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


FIRST_NS = 1_000_000_000                                   # a valid command on every topic
FUZZ_NS = {1_500_000_000 + k * 50_000_000 for k in range(40)}  # then a fuzzed one, 40 times
END = 5.0                                                  # [s] simulated


def stamp_ns(msg):
    return msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec


def test_fuzzed_commands_never_crash_the_plant_and_are_counted():
    rng = np.random.default_rng(20261214)
    plants = {v: plant(f'/{v}', vessel=v, state_rate=10.0) for v in VESSELS}
    topics = [(v, topic) for v, p in plants.items() for topic in p.inbox.topics]
    expected = {key: 0 for key in topics}

    def send(t_ns, final):
        if t_ns == FIRST_NS:                   # a valid command first: something in force
            for v, topic in topics:
                plants[v].receive(topic, valid_message(topic, plants[v].sim.model.command_fields))
        elif t_ns in FUZZ_NS:
            for v, topic in topics:
                msg, rejected = fuzz_message(topic, plants[v].sim.model.command_fields, rng)
                plants[v].receive(topic, msg)
                expected[v, topic] += rejected
    run(list(plants.values()), END, send)       # raises if a plant fails

    for v, p in plants.items():                 # still stepping, its state finite, to the end
        states = p.published['state']
        assert all(finite(m) for m in states), v
        assert stamp_ns(states[-1]) == END * 1e9, v
    counts = {}
    for p in plants.values():
        for d in p.published['/diagnostics']:
            for s in d.status:
                ns, _, name = s.name.partition('/plant: rejected ')
                if name:
                    counts[ns.strip('/'), name] = int(s.values[0].value)
    assert all(expected.values()) and counts == expected, expected
