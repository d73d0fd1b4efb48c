"""scripts/replay: replay a recorded manoeuvre, two ways.

    scripts/replay plant RUN [--set model.mass_surge=120 ...] [--out DIR]
        Re-drive the plant: a fresh plant, started from the bag's first `state`, gets the bag's
        recorded actuator commands (<ns>/cmd/*) in lockstep (bag/redrive.py), with the run's
        scenario (RUN/scenario.yaml, as scripts/run writes it) and seed; controllers are not
        started. Same model and seed: the same trajectory; `--set` shows what a change does.
    scripts/replay controller RUN --node PKG/EXECUTABLE [--param name=value ...] [--rate R]
        [--out DIR]
        Re-drive a controller: the player feeds it the bag's sensor topics, setpoints and /clock
        (everything but cmd/*, /diagnostics, /rosout) in lockstep with it (after each of its
        ticks the player waits for its commands); its commands are recorded. Its node
        parameters come from the scenario's entry for that executable, then --param.

RUN is a run directory of scripts/run (bag/ and scenario.yaml) or a bag directory (then
--scenario names the scenario). Writes DIR/bag, DIR/scenario.yaml, DIR/logs; prints a
comparison with the source run (scripts/compare does it in full) and DIR on the last line.
"""
import argparse
import copy
import datetime
import os
import re
import sys
import time

import yaml

from ..bag.reader import Bag, BagReadError
from ..bag.redrive import CommandFeed, initial_from_state
from ..bag.series import Decoder
from ..bag.stamps import cdr_stamp_ns
from ..models.base import ParameterError
from ..scenario import load_scenario, namespace, node_parameters
from .compare import compare_bags, exceeded, print_report
from .run import Graph, controller_topics, ros_args, run_plant, wait_for_recorder

STATE_FIELDS_12 = ('north', 'east', 'down', 'roll', 'pitch', 'heading', 'u', 'v', 'w', 'p', 'q',
                   'r')


def locate(run, scenario_name, sets):
    """(bag path, scenario dict) of a run directory or bag directory."""
    run = os.path.abspath(run)
    bag = os.path.join(run, 'bag') if os.path.isdir(os.path.join(run, 'bag')) else run
    path = scenario_name or os.path.join(os.path.dirname(bag), 'scenario.yaml')
    if not scenario_name and not os.path.isfile(path):
        raise FileNotFoundError(f'{path}: no scenario.yaml beside the bag; give --scenario')
    return bag, load_scenario(path, sets)


def first_state(bag, ns):
    topic = f'{ns}/state'
    if topic not in bag.topics:
        raise BagReadError(f'{bag.path}: no {topic} topic, so no initial state')
    decoder = Decoder(bag.topics)
    for _, _, data in bag.messages([topic]):
        return decoder.decode(topic, data)
    raise BagReadError(f'{bag.path}: {topic} has no message')


def recorded_commands(bag, ns):
    from ..nodes.plant import COMMAND_TOPICS
    out = {}
    for rel in COMMAND_TOPICS:
        topic = f'{ns}/{rel}'
        if topic in bag.topics:
            out[topic] = [(cdr_stamp_ns(data), data) for _, _, data in bag.messages([topic])]
    return {t: c for t, c in out.items() if c}


def prepare_out(out):
    if os.path.exists(os.path.join(out, 'bag')):
        raise FileNotFoundError(f'{out}/bag exists already: choose another --out')
    os.makedirs(os.path.join(out, 'logs'), exist_ok=True)
    return out


def default_out(kind, scenario):
    stamp = datetime.datetime.now().strftime('%Y%m%d-%H%M%S')
    return os.path.join('runs', f"replay-{kind}-{scenario['name']}-{stamp}")


class Driver:
    """In-process node: on each plant /clock tick, publishes what the CommandFeed says."""

    def __init__(self, node, commands, period_ns):
        from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
        from rosgraph_msgs.msg import Clock
        from ..nodes.common import CLOCK_QOS
        from ..nodes.plant import COMMAND_TOPICS
        from ..nodes.ros_convert import time_msg
        self.time_msg = time_msg
        qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                         history=HistoryPolicy.KEEP_LAST)
        self.feed = CommandFeed(commands, period_ns)
        self.pubs, self.types = {}, {}
        for topic in commands:
            rel = topic.rsplit('/cmd/', 1)[1]
            msg_type = COMMAND_TOPICS[f'cmd/{rel}'][0]
            self.types[topic] = msg_type
            self.pubs[topic] = node.create_publisher(msg_type, topic, qos)
        node.create_subscription(Clock, '/clock', self.on_clock, CLOCK_QOS)

    def on_clock(self, msg):
        from rclpy.serialization import deserialize_message
        t_ns = msg.clock.sec * 1_000_000_000 + msg.clock.nanosec
        for topic, data, stamp, restamp in self.feed.on_tick(t_ns):
            if restamp:
                m = deserialize_message(data, self.types[topic])
                m.header.stamp = self.time_msg(stamp)
                self.pubs[topic].publish(m)
            else:
                self.pubs[topic].publish(data)


def replay_plant(a):
    import rclpy
    src_bag, scenario = locate(a.run, a.scenario, a.set)
    ns = namespace(scenario)
    bag = Bag(src_bag)
    for problem in bag.problems:
        print(f'replay: {problem}', file=sys.stderr)
    commands = recorded_commands(bag, ns)
    if not commands:
        raise BagReadError(f'{src_bag}: no {ns}/cmd/* actuator commands to replay')
    sc = copy.deepcopy(scenario)
    extras = {k: v for k, v in (sc.get('initial') or {}).items() if k not in STATE_FIELDS_12}
    sc['initial'] = {**initial_from_state(first_state(bag, ns)), **extras}
    sc['nodes'], sc['setpoints'], sc['mode'] = [], [], 'lockstep'
    sc['lockstep_topics'] = sorted(t[len(ns) + 1:] for t in commands)
    sc['replay_of'] = src_bag
    out = prepare_out(os.path.abspath(a.out or default_out('plant', scenario)))
    with open(os.path.join(out, 'scenario.yaml'), 'w') as f:
        yaml.safe_dump(sc, f, sort_keys=False)
    period_ns = int(round(1e9 / float(sc['control_rate'])))
    graph = Graph(out)
    rclpy.init()
    node = rclpy.create_node('replay_driver')
    failed = []
    try:
        graph.start('recorder', 'vessel_sim', 'recorder',
                    ros_args('/', {'output': os.path.join(out, 'bag'), 'all': True}))
        Driver(node, commands, period_ns)
        missing = wait_for_recorder(node, list(commands))
        if missing:
            print(f'replay: recorder not subscribed to {missing}', file=sys.stderr)
        failed = run_plant(graph, node, sc, ns, poll=0.05)
    finally:
        graph.stop()
        node.destroy_node()
        rclpy.try_shutdown()
    return out, failed, src_bag, [f'{ns}/state', f'{ns}/odom']


def replay_controller(a):
    import rclpy
    src_bag, scenario = locate(a.run, a.scenario, a.set)
    ns = namespace(scenario)
    package, _, executable = a.node.partition('/')
    if not executable:
        raise ParameterError('--node', a.node, 'PACKAGE/EXECUTABLE')
    entry = next((n for n in scenario['nodes'] if n['executable'] == executable),
                 {'package': package, 'executable': executable})
    params = node_parameters(scenario, entry)
    for item in a.param:
        key, sep, text = item.partition('=')
        if not sep:
            raise ParameterError('--param', item, 'name=value')
        params[key] = yaml.safe_load(text)
    bag = Bag(src_bag)
    out = prepare_out(os.path.abspath(a.out or default_out('controller', scenario)))
    with open(os.path.join(out, 'scenario.yaml'), 'w') as f:
        yaml.safe_dump({**scenario, 'nodes': [{**entry, 'parameters': params}],
                        'replay_of': src_bag}, f, sort_keys=False)
    graph = Graph(out)
    rclpy.init()
    node = rclpy.create_node('replay_controller')
    failed = []
    try:
        graph.start('recorder', 'vessel_sim', 'recorder',
                    ros_args('/', {'output': os.path.join(out, 'bag'), 'all': True}))
        graph.start('controller', package, executable, ros_args(ns, params))
        deadline = time.monotonic() + 20.0
        answers = []
        while not answers and time.monotonic() < deadline:   # its publishers, once discovered
            answers = [t for t in controller_topics(node, ns, [entry.get('name') or executable])
                       if t in bag.topics]
        if not answers:
            raise BagReadError(f'{src_bag}: {executable} publishes no topic of the bag '
                               'to compare with')
        wait_for_recorder(node, answers)
        # The player starts once each topic the controller reads from the bag is matched to
        # both it and the recorder (a sample sent before the match would be lost to it), plus
        # 1 s: our writer can see the match before the controller's reader does.
        exclude = r'(/cmd/|^/diagnostics$|^/rosout$)'
        inputs = sorted({t for t, _ in node.get_subscriber_names_and_types_by_node(
            entry.get('name') or executable, ns) if t in bag.topics and
            not re.search(exclude, t)} | {'/clock'})
        period = 1.0 / float(params.get('rate', scenario['control_rate']))
        player = graph.start('player', 'vessel_sim', 'player',
                             [src_bag, '--exclude', exclude, '--rate', str(a.rate),
                              '--wait-for', *inputs, '--wait-count', '2', '--delay', '1.0',
                              '--lockstep', *answers, '--lockstep-period', repr(period)])
        while player.poll() is None:
            rclpy.spin_once(node, timeout_sec=0.1)
            if graph.failed():
                break
        time.sleep(0.5)
        failed = [f for f in graph.failed() if f[0] != 'player' or f[1] != 1]
    finally:
        graph.stop()
        node.destroy_node()
        rclpy.try_shutdown()
    return out, failed, src_bag, answers


def main(argv=None):
    ap = argparse.ArgumentParser(prog='scripts/replay', description=__doc__.split('\n')[0])
    ap.add_argument('mode', choices=['plant', 'controller'])
    ap.add_argument('run', help='run directory (bag/ + scenario.yaml) or bag directory')
    ap.add_argument('--scenario', default=None, help='scenario name or file (if RUN has none)')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                    help='override a scenario entry for the replay (e.g. model.mass_surge=120)')
    ap.add_argument('--node', default=None, help='controller mode: PACKAGE/EXECUTABLE')
    ap.add_argument('--param', action='append', default=[], metavar='NAME=VALUE')
    ap.add_argument('--rate', type=float, default=20.0,
                    help='controller mode: playback rate limit (lockstep with the controller)')
    ap.add_argument('--out', default=None)
    a = ap.parse_args(argv)
    if a.mode == 'controller' and not a.node:
        ap.error('controller mode needs --node PACKAGE/EXECUTABLE')
    try:
        out, failed, src, topics = (replay_plant if a.mode == 'plant' else replay_controller)(a)
    except (BagReadError, FileNotFoundError, ParameterError) as err:
        print(f'replay: {err}', file=sys.stderr)
        return 2
    for label, code in failed:
        print(f'replay: {label} exited with code {code}; see {out}/logs/{label}.log',
              file=sys.stderr)
    if not failed and topics:
        report = compare_bags(src, os.path.join(out, 'bag'), topics)
        print_report(report, 1e-9)
        bad = exceeded(report, 1e-9)
        print(f'{len(bad)} fields differ from the recorded run' if bad
              else 'identical to the recorded run (within 1e-9)')
    print(out)
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
