"""A scenario's closed loop without ROS, in one process (`scripts/run SCENARIO --library`; the
laws' log goes to out_dir/logs/library.log): the world's plants, the scenario's laws
(controllers, manoeuvre driver; loaded by package and executable name as the container does),
its setpoints and commands, on the tick semantics of the lockstep graph (docs/lockstep.md),
writing the same bag as the graph: per topic, the same sequence of (log time, CDR bytes).

What the graph guarantees by its barrier, this loop does by construction: at each grid point the
plants publish the samples due and /clock; at each tick of a law, the laws compute in the order
their inputs require (a producer before its readers), each with the messages of its window
handed over sorted by (stamp, input order, arrival), exactly as its ROS shell does; their outputs
reach the plant before it applies the commands due and integrates (runtime/engine.py). Messages
are encoded to CDR once, for the bag; a reader in the loop gets its own message object built
from the values, equal to what it would decode from DDS (runtime/bus.py). No rclpy.
"""
import logging
import os
import time

from rosgraph_msgs.msg import Clock

from ..bag.writer import BagWriter
from ..parameters import ParamReader
from ..registry import law_class
from ..scenario import namespace, node_name, node_parameters, topic_name, vessel_parameters
from . import convert
from .bus import ColumnsSink, MemoryBus
from .engine import Engine, LawRunner, Laws
from .law import LawContext
from .messages import Encoded
from .setpoints import setpoint_messages
from .vessel import VesselPlant
from .world import World

RELIABLE = {'depth': 1000}
LATCHED = {'depth': 100, 'durability': 'transient_local'}
CLOCK = {'depth': 100}


def build(world, bus, log):
    """(World, Laws) of a scenario's world, wired to `bus`."""
    plants = []
    for v in world['vessels']:
        ns = namespace(v)
        p = ParamReader(vessel_parameters(v, ros=False))
        plant = VesselPlant.from_params(p, ns, None, log, environment=world['environment'],
                                        world_seed=world['seed'],
                                        shared=len(world['vessels']) > 1)
        p.finish()
        for rel, typ in plant.topics:
            bus.topic(topic_name(ns, rel), typ, LATCHED if rel in plant.latched else RELIABLE)
        plant.emit = lambda topic, out, ns=ns: bus.publish(topic_name(ns, topic), out)
        plants.append(plant)
    runners = []
    for v in world['vessels']:
        ns = namespace(v)
        for n in v['nodes']:
            fq = f'{ns}/{node_name(n)}'
            p = ParamReader(node_parameters(world, n, v))
            law = law_class(n['package'], n['executable'])(p, LawContext(
                fq, log, lambda m: bus.publish('/diagnostics', Encoded.of(m))))
            p.finish()
            runner = LawRunner(law, fq, ns, bus.publish)
            for topic, port in runner.outputs:
                bus.topic(topic, port.type, RELIABLE)
            for topic in runner.inputs:
                bus.subscribe(topic, lambda name, stamp, msg, r=runner: r.inbox(name, stamp, msg))
            runners.append(runner)
    for v, plant in zip(world['vessels'], plants):     # commands from the laws to the plant
        for rel in plant.inbox.topics:
            bus.subscribe(topic_name(namespace(v), rel),
                          lambda name, stamp, msg, plant=plant, rel=rel: plant.receive(rel, msg))
    return World(plants), Laws(runners)


class CaseTimeout(RuntimeError):
    """A run went past its deadline (a campaign's --case-timeout)."""


def run(world, out_dir, progress=None, bag=True, columns=None, deadline=None):
    """Run the world's closed loop to its duration: out_dir/bag (unless `bag` is false) and
    out_dir/logs/library.log; every message also into `columns` (bag/columns.py Columns) when
    given. `progress(t_ns)`: called now and then with the simulated time; `deadline`: a
    time.monotonic() past which the run stops with CaseTimeout. Returns the bag's path or
    None."""
    os.makedirs(os.path.join(out_dir, 'logs'), exist_ok=True)
    logger = logging.getLogger(f'vessel_sim.library.{id(world)}')
    logger.propagate = False
    handler = logging.FileHandler(os.path.join(out_dir, 'logs', 'library.log'))
    handler.setFormatter(logging.Formatter('[%(levelname)s] %(message)s'))
    logger.addHandler(handler)
    logger.setLevel(logging.INFO)

    def log(level, text):
        logger.log({0: logging.INFO, 1: logging.WARNING}.get(level, logging.ERROR), text)
    path = os.path.join(out_dir, 'bag') if bag else None
    sinks = ([BagWriter(path)] if bag else []) + ([ColumnsSink(columns)] if columns else [])
    try:
        bus = MemoryBus(sinks)
        bus.topic('/clock', Clock, CLOCK)
        sim, laws = build(world, bus, log)
        for v in sim.vessels:                   # latched, before the first /clock (as the plant)
            for topic, out in v.static_messages():
                v.emit(topic, out)
        for topic, msg_type, msg in setpoint_messages(world):
            bus.topic(topic, msg_type, LATCHED)
            bus.publish(topic, Encoded.of(msg))
        Engine(sim, float(world['duration']), lambda t: bus.publish('/clock', convert.clock(t), t),
               laws.tick, running=None if deadline is None else _before(deadline)).run(progress)
    finally:
        if bag:
            sinks[0].close()
        logger.removeHandler(handler)
        handler.close()
    return path


def _before(deadline):
    def running():
        if time.monotonic() > deadline:
            raise CaseTimeout('past its deadline (case timeout)')
        return True
    return running
