"""A scenario's closed loop without ROS, in one process (`scripts/run SCENARIO --library`; the
laws' log goes to out_dir/logs/library.log): the world's plants, the scenario's laws
(controllers, manoeuvre driver; loaded by package and executable name as the container does),
its setpoints and commands, on the tick semantics of the lockstep graph (docs/lockstep.md),
writing the same bag as the graph: per topic, the same sequence of (log time, CDR bytes).

What the graph guarantees by its barrier, this loop does by construction: at each grid point the
plants publish the samples due and /clock; at each tick of a law, the laws compute in the order
their inputs require (a producer before its readers), each with the messages of its window
handed over sorted by (stamp, input order, arrival), exactly as its ROS shell does; their outputs
reach the plant before it applies the commands due and integrates. Messages travel as the CDR
bytes of runtime/cdr.py and are decoded for a law with rclpy.serialization, as a subscriber's
executor decodes them (no ROS context is used).
"""
import logging
import os

from rclpy.serialization import deserialize_message
from rosgraph_msgs.msg import Clock

from ..bag.msgdefs import stamp_reader
from ..bag.writer import BagWriter
from ..param_reader import ParamReader
from ..scenario import namespace, node_name, node_parameters, vessel_parameters
from . import convert
from .cdr import serialize
from .law import LawContext, law_class
from .vessel import VesselPlant
from .world import World

RELIABLE = {'depth': 1000}
LATCHED = {'depth': 100, 'durability': 'transient_local'}
CLOCK = {'depth': 100}


def _type_name(cls):
    return f'{cls.__module__.split(".")[0]}/msg/{cls.__name__}'


class _Bus:
    """Publications: recorded in the bag, and handed to the laws that read the topic."""

    def __init__(self, writer):
        self.writer = writer
        self.readers = {}        # topic -> [(law runner, input index)]
        self.types = {}
        self.stamps = {}         # topic -> how to read a message's time (None: headerless)
        self.clock_ns = 0

    def topic(self, name, msg_type, qos):
        if name not in self.types:
            self.types[name] = msg_type
            self.stamps[name] = stamp_reader(_type_name(msg_type))
            self.writer.add_topic(name, _type_name(msg_type), [qos])

    def publish(self, name, data, t_ns=None):
        """Record `data` (bytes) at t_ns, else at its time as the recorder reads it (header
        stamp, first transform), else at the latest /clock, and deliver it."""
        stamp = t_ns
        if stamp is None and self.stamps[name] is not None:
            stamp = self.stamps[name](data)
        if stamp is None:
            stamp = self.clock_ns
        elif name == '/clock':
            self.clock_ns = stamp
        self.writer.write(name, stamp, data)
        readers = self.readers.get(name)
        if readers:
            msg = deserialize_message(data, self.types[name])
            for runner, index in readers:
                runner.inbox(index, name, stamp, msg)


class _LawRunner:
    """One law with its ROS shell's delivery rule (nodes/participant.py, lockstep/follower.py)."""

    def __init__(self, law, fq_name, ns, bus):
        self.law, self.name, self.bus = law, fq_name, bus
        self.inputs = [_resolve(ns, p.topic) for p in law.inputs]
        self.schedule = {t for t, p in zip(self.inputs, law.inputs) if p.schedule}
        self.outputs = [(_resolve(ns, p.topic), p) for p in law.outputs]
        self.output_topic = {p.topic: fq for fq, p in self.outputs}
        self.port_topic = {_resolve(ns, p.topic): p.topic for p in law.inputs}
        self.held, self.seq = [], 0

    def inbox(self, index, topic, stamp, msg):
        self.seq += 1
        self.held.append((stamp, index, self.seq, topic, msg))

    def tick(self, t_ns):
        due = sorted((m for m in self.held if m[3] in self.schedule or m[0] <= t_ns),
                     key=lambda m: m[:3])
        self.held = [m for m in self.held if not (m[3] in self.schedule or m[0] <= t_ns)]
        messages = [(self.port_topic[m[3]], m[4]) for m in due]
        for topic, msg in self.law.tick(t_ns, messages):
            self.bus.publish(self.output_topic[topic],
                             msg if isinstance(msg, bytes) else serialize(msg))
        self.law.diag.maybe_publish(t_ns)


def _resolve(ns, topic):
    return topic if topic.startswith('/') else f'{ns.rstrip("/")}/{topic}'


def _ordered(runners):
    """Producers before their readers (the chain station keeping -> allocator)."""
    out, left = [], list(runners)
    while left:
        ready = [r for r in left if not any(
            set(r.inputs) & {t for t, _ in o.outputs} for o in left if o is not r)]
        if not ready:                   # a cycle: the graph would stall on it as well
            raise ValueError('laws reading each other\'s outputs at one tick: '
                             + ', '.join(r.name for r in left))
        out += ready
        left = [r for r in left if r not in ready]
    return out


def build(world, bus, log):
    """(World, [law runners]) of a scenario's world."""
    plants = []
    for v in world['vessels']:
        ns = namespace(v)
        p = ParamReader(vessel_parameters(v))
        plant = VesselPlant.from_params(p, ns, None, log, environment=world['environment'],
                                        world_seed=world['seed'],
                                        shared=len(world['vessels']) > 1)
        p.finish()
        for rel, typ in plant.topics:
            bus.topic(_resolve(ns, rel), typ, LATCHED if rel in plant.latched else RELIABLE)
        plant.emit = lambda topic, data, ns=ns: bus.publish(_resolve(ns, topic), data)
        plants.append(plant)
    runners = []
    for v in world['vessels']:
        ns = namespace(v)
        for n in v['nodes']:
            fq = f'{ns}/{node_name(n)}'
            p = ParamReader(node_parameters(world, n))
            law = law_class(n['package'], n['executable'])(p, LawContext(
                fq, log, lambda m: bus.publish('/diagnostics', serialize(m))))
            p.finish()
            runner = _LawRunner(law, fq, ns, bus)
            for topic, port in runner.outputs:
                bus.topic(topic, port.type, RELIABLE)
            for i, topic in enumerate(runner.inputs):
                bus.readers.setdefault(topic, []).append((runner, i))
            runners.append(runner)
    for v, plant in zip(world['vessels'], plants):     # commands from the laws to the plant
        ns = namespace(v)
        for rel in plant.inbox.topics:
            bus.readers.setdefault(_resolve(ns, rel), []).append((_PlantInput(plant, rel), 0))
    return World(plants), _ordered(runners)


class _PlantInput:
    def __init__(self, plant, topic):
        self.plant, self.topic = plant, topic

    def inbox(self, index, topic, stamp, msg):
        self.plant.receive(self.topic, msg)


def publish_setpoints(world, bus):
    """The scenario's setpoints, as the runner publishes them at start-up."""
    for i, v in enumerate(world['vessels']):
        ns = namespace(v)
        for j, sp in enumerate(v['setpoints']):
            path = f'setpoints.{j}' if len(world['vessels']) == 1 else f'vessels.{i}.setpoints.{j}'
            msg_type = convert.message_type(sp['type'])
            msg = convert.fill_message(msg_type(), sp.get('fields') or {}, f'{path}.fields.')
            msg.header.stamp = convert.time_msg(int(round(float(sp.get('t', 0.0)) * 1e9)))
            topic = _resolve(ns, sp['topic'])
            bus.topic(topic, msg_type, LATCHED)
            bus.publish(topic, serialize(msg))


def run(world, out_dir, progress=None):
    """Run the world's closed loop to its duration; writes out_dir/bag, returns its path.
    `progress(t_ns)`: called now and then with the simulated time."""
    os.makedirs(os.path.join(out_dir, 'logs'), exist_ok=True)
    logger = logging.getLogger(f'vessel_sim.library.{id(world)}')
    logger.propagate = False
    handler = logging.FileHandler(os.path.join(out_dir, 'logs', 'library.log'))
    handler.setFormatter(logging.Formatter('[%(levelname)s] %(message)s'))
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)

    def log(level, text):
        logger.log({0: logging.INFO, 1: logging.WARNING}.get(level, logging.ERROR), text)
    bag = os.path.join(out_dir, 'bag')
    writer = BagWriter(bag)
    bus = _Bus(writer)
    bus.topic('/clock', Clock, CLOCK)
    sim, runners = build(world, bus, log)
    for v in sim.vessels:                   # latched, before the first /clock (as the plant)
        for topic, data in v.static_messages():
            v.emit(topic, data)
    publish_setpoints(world, bus)
    end = sim.end_ns(float(world['duration']))
    while True:
        t = sim.t_ns
        final = t >= end
        sim.publish()
        if final:
            for v in sim.vessels:
                v.diag.publish(t)
        bus.publish('/clock', convert.clock(t), t)
        for runner in runners:
            if t % runner.law.period_ns == 0:
                runner.tick(t)
        if progress is not None and t % 1_000_000_000 == 0:
            progress(t)
        if final:
            break
        sim.advance()
    writer.close()
    logger.removeHandler(handler)
    handler.close()
    return bag
