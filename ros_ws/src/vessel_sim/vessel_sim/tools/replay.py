"""scripts/replay: replay a recorded manoeuvre, two ways.

    scripts/replay plant RUN [--vessel NAME] [--set model.mass_surge=120 ...] [--out DIR]
        Re-drive the plant: a fresh plant, started from the bag's first `state`, gets the bag's
        recorded actuator commands (<ns>/cmd/*) in lockstep from a participant that replays
        them (runtime/replay_commands.py), with the run's scenario (RUN/scenario.yaml, as
        scripts/run writes it) and seed; controllers are not started. Same model and seed: the
        same trajectory; `--set` shows what a change does.
    scripts/replay controller RUN --node PKG/EXECUTABLE [--vessel NAME] [--param name=value ...]
        [--rate R] [--out DIR]
        Re-drive a controller: the player feeds it the bag's sensor topics, setpoints and /clock
        (everything but cmd/*, /diagnostics, /rosout) and coordinates the lockstep barrier with
        it, as the plant did; its commands are recorded. Its node parameters come from the
        scenario's entry for that executable, then --param.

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

import yaml

from ..bag.reader import Bag, BagReadError
from ..bag.redrive import initial_from_state
from ..bag.series import Decoder
from ..parameters import ParameterError
from ..runtime.replay_commands import recorded_commands
from ..scenario import load_scenario, namespace, node_name, node_parameters, to_file
from .compare import compare_bags, exceeded, print_report
from .progress import Progress, watch_ticks
from .run import Graph, recorder_args, ros_args, write_plant_params

STATE_FIELDS_12 = ('north', 'east', 'down', 'roll', 'pitch', 'heading', 'u', 'v', 'w', 'p', 'q',
                   'r')
NOT_REPLAYED = r'(/cmd/|^/diagnostics$|^/rosout$)'


def locate(run, scenario_name, sets, vessel_name):
    """(bag path, world, the vessel replayed) of a run directory or bag directory."""
    run = os.path.abspath(run)
    bag = os.path.join(run, 'bag') if os.path.isdir(os.path.join(run, 'bag')) else run
    path = scenario_name or os.path.join(os.path.dirname(bag), 'scenario.yaml')
    if not scenario_name and not os.path.isfile(path):
        raise FileNotFoundError(f'{path}: no scenario.yaml beside the bag; give --scenario')
    world = load_scenario(path, sets)
    names = [v['name'] for v in world['vessels']]
    if vessel_name is None and len(names) == 1:
        vessel_name = names[0]
    if vessel_name not in names:
        raise ParameterError('--vessel', vessel_name, 'one of ' + ', '.join(names))
    return bag, world, world['vessels'][names.index(vessel_name)]


def first_state(bag, ns):
    topic = f'{ns}/state'
    if topic not in bag.topics:
        raise BagReadError(f'{bag.path}: no {topic} topic, so no initial state')
    decoder = Decoder(bag.topics)
    for _, _, data in bag.messages([topic]):
        return decoder.decode(topic, data)
    raise BagReadError(f'{bag.path}: {topic} has no message')


def prepare_out(out):
    if os.path.exists(os.path.join(out, 'bag')):
        raise FileNotFoundError(f'{out}/bag exists already: choose another --out')
    os.makedirs(os.path.join(out, 'logs'), exist_ok=True)
    return out


def default_out(kind, world):
    stamp = datetime.datetime.now().strftime('%Y%m%d-%H%M%S')
    return os.path.join('runs', f"replay-{kind}-{world['name']}-{stamp}")


def _until_done(graph, proc, executor):
    while proc.poll() is None and not graph.failed():
        executor.spin_once(timeout_sec=0.1)


def replay_plant(a):
    import rclpy
    from ..nodes.common import make_executor, ros_init
    from ..nodes.participant import Participant
    from ..runtime.replay_commands import ReplayCommands
    src_bag, world, vessel = locate(a.run, a.scenario, a.set, a.vessel)
    ns = namespace(vessel)
    bag = Bag(src_bag)
    for problem in bag.problems:
        print(f'replay: {problem}', file=sys.stderr)
    if not recorded_commands(bag, ns):
        raise BagReadError(f'{src_bag}: no {ns}/cmd/* actuator commands to replay')
    w = copy.deepcopy(world)
    v = next(x for x in w['vessels'] if x['name'] == vessel['name'])
    extras = {k: x for k, x in v['initial'].items() if k not in STATE_FIELDS_12}
    v['initial'] = {**initial_from_state(first_state(bag, ns)), **extras}
    v['nodes'], v['setpoints'], v['commands'] = [], [], []
    w['vessels'], w['mode'] = [v], 'lockstep'
    out = prepare_out(os.path.abspath(a.out or default_out('plant', world)))
    with open(os.path.join(out, 'scenario.yaml'), 'w') as f:
        yaml.safe_dump(to_file({**w, 'replay_of': src_bag}), f, sort_keys=False)
    graph = Graph(out)
    ros_init()
    executor = make_executor()
    feed = None
    failed = []
    progress = Progress(w['duration'], 'replayed')
    try:
        feed = Participant(ReplayCommands, namespace=ns, parameters={
            'bag': src_bag, 'namespace': ns, 'rate': float(w['control_rate'])})
        executor.add_node(feed)
        watch_ticks(feed, [ns], progress)
        params = write_plant_params(w, os.path.join(out, 'logs', 'plant_params.yaml'),
                                    [f'{ns}/replay_commands', '/recorder'],
                                    bag=os.path.join(out, 'bag'))
        plant = graph.start('plant', 'vessel_sim', 'plant', ['--ros-args', '--params-file', params])
        _until_done(graph, plant, executor)
        failed = graph.failed()
    finally:
        progress.close()
        graph.stop()
        if feed is not None:
            feed.destroy_node()
        rclpy.try_shutdown()
    return out, failed, src_bag, [f'{ns}/state', f'{ns}/odom']


def replay_controller(a):
    import rclpy
    from ..nodes.common import make_executor, ros_init
    src_bag, world, vessel = locate(a.run, a.scenario, a.set, a.vessel)
    ns = namespace(vessel)
    package, _, executable = a.node.partition('/')
    if not executable:
        raise ParameterError('--node', a.node, 'PACKAGE/EXECUTABLE')
    entry = next((n for n in vessel['nodes'] if n['executable'] == executable),
                 {'package': package, 'executable': executable})
    params = node_parameters(world, entry, vessel)
    for item in a.param:
        key, sep, text = item.partition('=')
        if not sep:
            raise ParameterError('--param', item, 'name=value')
        params[key] = yaml.safe_load(text)
    Bag(src_bag)      # readable, or one line now
    out = prepare_out(os.path.abspath(a.out or default_out('controller', world)))
    with open(os.path.join(out, 'scenario.yaml'), 'w') as f:
        v = {**vessel, 'nodes': [{**entry, 'parameters': params}]}
        yaml.safe_dump(to_file({**world, 'vessels': [v], 'replay_of': src_bag}), f,
                       sort_keys=False)
    graph = Graph(out)
    ros_init()
    node = rclpy.create_node('replay_controller')
    executor = make_executor()
    executor.add_node(node)
    failed = []
    progress = Progress(world['duration'], 'replayed')
    watch_ticks(node, [ns], progress)
    try:
        graph.start('recorder', 'vessel_sim', 'recorder', recorder_args(out, [ns]))
        graph.start('controller', package, executable,
                    ros_args(ns, params, entry.get('name')))
        player = graph.start('player', 'vessel_sim', 'player', [
            src_bag, '--exclude', NOT_REPLAYED, '--rate', str(a.rate), '--lockstep',
            '--participants', f'{ns}/{node_name(entry)}', '/recorder'])
        _until_done(graph, player, executor)
        failed = [f for f in graph.failed() if f[0] != 'player' or f[1] != 1]
    finally:
        progress.close()
        graph.stop()
        node.destroy_node()
        rclpy.try_shutdown()
    produced = Bag(os.path.join(out, 'bag')).topics if not failed else {}
    answers = sorted(t for t in produced if re.search(r'/cmd/', t) and t in Bag(src_bag).topics)
    return out, failed, src_bag, answers


def main(argv=None):
    ap = argparse.ArgumentParser(prog='scripts/replay', description=__doc__.split('\n')[0])
    ap.add_argument('mode', choices=['plant', 'controller'])
    ap.add_argument('run', help='run directory (bag/ + scenario.yaml) or bag directory')
    ap.add_argument('--scenario', default=None, help='scenario name or file (if RUN has none)')
    ap.add_argument('--vessel', default=None, help='the vessel replayed (worlds of several)')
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
