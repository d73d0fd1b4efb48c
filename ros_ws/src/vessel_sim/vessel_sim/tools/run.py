"""scripts/run: bring up a scenario's node graph, record it, and write summary.json and plots.

    scripts/run [SCENARIO] [--out DIR] [--set key=value ...] [--list]

Processes, each started as `ros2 run` would (tools/ros2run.py): the recorder, the scenario's
controllers, then the plant (which waits until the recorder subscribes to all its outputs and
the lockstep command topics have publishers). This process publishes the scenario's setpoints
(transient local, stamped with their activation time), waits for the plant to finish its
duration, stops the others with SIGINT, then computes the metrics and plots from the bag.
"""
import argparse
import datetime
import importlib
import json
import math
import os
import signal
import subprocess
import sys
import time

from ..scenario import list_scenarios, load_scenario, namespace, node_parameters, \
    plant_parameters, ros_value
from .ros2run import executable_path

DEFAULT_SCENARIO = 'rov_station_keeping'


def ros_args(ns, params, name=None):
    args = ['--ros-args', '-r', f'__ns:={ns}']
    if name:
        args += ['-r', f'__node:={name}']
    for k, v in params.items():
        args += ['-p', f'{k}:={ros_value(v)}']
    return args


def stop_process(proc, sig=signal.SIGINT, timeout=10.0):
    """Ask a child to stop (SIGINT: a node's clean shutdown), kill it after `timeout` s; returns
    its exit code."""
    if proc.poll() is None:
        proc.send_signal(sig)
        try:
            proc.wait(timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    return proc.returncode


class Graph:
    """The child processes of one run, their logs, and an orderly shutdown."""

    def __init__(self, out_dir):
        self.out_dir = out_dir
        self.procs = []

    def start(self, label, package, executable, args):
        log = open(os.path.join(self.out_dir, 'logs', f'{label}.log'), 'w')
        cmd = [executable_path(package, executable)] + args
        log.write(' '.join(cmd) + '\n')
        log.flush()
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
        self.procs.append((label, proc, log))
        return proc

    def stop(self, timeout=10.0):
        for _, proc, _ in reversed(self.procs):
            stop_process(proc, timeout=timeout)
        for _, _, log in self.procs:
            log.close()

    def failed(self):
        return [(label, p.returncode) for label, p, _ in self.procs
                if p.poll() is not None and p.returncode not in (0, -2)]


def publish_setpoints(node, scenario, ns):
    """Publishers kept alive for the run (transient local: late joiners get them)."""
    from vessel_control.nodes.controller import SETPOINT_QOS
    from ..nodes.common import fill_message, message_type
    from ..nodes.ros_convert import time_msg
    pubs = {}
    for i, sp in enumerate(scenario['setpoints']):
        topic = sp['topic'] if sp['topic'].startswith('/') else f"{ns}/{sp['topic']}"
        msg_type = message_type(sp['type'])
        if topic not in pubs:
            pubs[topic] = node.create_publisher(msg_type, topic, SETPOINT_QOS)
        msg = fill_message(msg_type(), sp.get('fields') or {}, f'setpoints.{i}.fields.')
        msg.header.stamp = time_msg(int(round(float(sp.get('t', 0.0)) * 1e9)))
        pubs[topic].publish(msg)
    return pubs


def controller_topics(node, ns, names, timeout=20.0):
    """Topics published by the controller nodes, once they are all up."""
    import rclpy
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.1)
        up = set(node.get_node_names_and_namespaces())
        if all((n, ns) in up for n in names):
            break
    topics = set()
    for n in names:
        try:
            for topic, _ in node.get_publisher_names_and_types_by_node(n, ns):
                if topic not in ('/rosout', '/parameter_events', '/diagnostics'):
                    topics.add(topic)
        except Exception:   # node not (yet) in the graph: the plant's lockstep wait covers it
            pass
    return sorted(topics)


def wait_for_recorder(node, topics, timeout=20.0):
    """Until the recorder subscribes to each of `topics` (so nothing is missed at start)."""
    import rclpy
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        rclpy.spin_once(node, timeout_sec=0.1)
        missing = [t for t in topics
                   if not any(i.node_name == 'recorder' for i in node.get_subscriptions_info_by_topic(t))]
        if not missing:
            return []
    return missing


def run_plant(graph, node, scenario, ns, poll=0.1):
    """Start the plant (it waits for the recorder), spin `node` until the plant ends or another
    process fails; returns the failed processes."""
    import rclpy
    params = plant_parameters(scenario)
    params['wait_for_node'] = 'recorder'
    plant = graph.start('plant', 'vessel_sim', 'plant', ros_args(ns, params))
    while plant.poll() is None:
        rclpy.spin_once(node, timeout_sec=poll)
        if graph.failed():
            break
    return graph.failed()


def run(scenario, out_dir):
    import rclpy
    ns = namespace(scenario)
    os.makedirs(os.path.join(out_dir, 'logs'), exist_ok=True)
    with open(os.path.join(out_dir, 'scenario.yaml'), 'w') as f:
        import yaml
        yaml.safe_dump(scenario, f, sort_keys=False)
    graph = Graph(out_dir)
    rclpy.init()
    node = rclpy.create_node('scenario_runner')
    wall0 = time.monotonic()
    try:
        bag = os.path.join(out_dir, 'bag')
        graph.start('recorder', 'vessel_sim', 'recorder',
                    ros_args('/', {'output': bag, 'all': True, 'use_sim_time': True}))
        for i, n in enumerate(scenario['nodes']):
            graph.start(f"{i}_{n['executable']}", n['package'], n['executable'],
                        ros_args(ns, node_parameters(scenario, n)))
        pubs = publish_setpoints(node, scenario, ns)
        names = [n.get('name') or n['executable'] for n in scenario['nodes']]
        missing = wait_for_recorder(node, list(pubs) + controller_topics(node, ns, names))
        if missing:
            print(f'warning: recorder not subscribed to {missing}', file=sys.stderr)
        failed = run_plant(graph, node, scenario, ns)
        wall = time.monotonic() - wall0
    finally:
        graph.stop()
        node.destroy_node()
        rclpy.try_shutdown()
    if failed:
        for label, code in failed:
            print(f'{label} exited with code {code}; see {out_dir}/logs/{label}.log',
                  file=sys.stderr)
        raise SystemExit(1)
    return bag, wall


def summarise(scenario, bag, out_dir, wall):
    from ..bag.series import read_series
    series = read_series(bag)
    summary = {'scenario': scenario['name'], 'vessel': scenario['vessel'],
               'duration_s': scenario['duration'], 'seed': scenario['seed'],
               'wall_time_s': round(wall, 2),
               'real_time_factor': round(scenario['duration'] / wall, 2) if wall > 0 else None}
    if scenario.get('metrics'):
        summary['metrics'] = _call(scenario['metrics'], series, scenario)
    plots = []
    if scenario.get('plots'):
        plots = _call(scenario['plots'], series, scenario, out_dir)
    summary['plots'] = [os.path.basename(p) for p in plots]
    with open(os.path.join(out_dir, 'summary.json'), 'w') as f:
        json.dump(_json_safe(summary), f, indent=2, sort_keys=False, allow_nan=False)
    return summary


def _json_safe(v):
    """Strict JSON: numpy scalars to Python, NaN/inf (a measure not reached) to null."""
    if isinstance(v, dict):
        return {str(k): _json_safe(x) for k, x in v.items()}
    if isinstance(v, (list, tuple)):
        return [_json_safe(x) for x in v]
    if hasattr(v, 'item') and not isinstance(v, (str, bytes)):
        v = v.item()
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v


def _call(ref, *args):
    module, func = ref.split(':')
    return getattr(importlib.import_module(module), func)(*args)


def main(argv=None):
    ap = argparse.ArgumentParser(prog='scripts/run', description=__doc__.split('\n')[0])
    ap.add_argument('scenario', nargs='?', default=DEFAULT_SCENARIO)
    ap.add_argument('--out', help='output directory (default runs/<scenario>-<time>)')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                    help='override a scenario entry, e.g. duration=30 or model.mass_surge=110')
    ap.add_argument('--list', action='store_true', help='list the scenarios and exit')
    a = ap.parse_args(argv)
    if a.list:
        for name, text in list_scenarios().items():
            print(f'{name:45s} {text}')
        return 0
    try:
        scenario = load_scenario(a.scenario, a.set)
    except (FileNotFoundError, ValueError) as e:
        print(f'scripts/run: {e}', file=sys.stderr)
        return 2
    stamp = datetime.datetime.now().strftime('%Y%m%d-%H%M%S')
    out_dir = os.path.abspath(a.out or os.path.join('runs', f"{scenario['name']}-{stamp}"))
    os.makedirs(out_dir, exist_ok=True)
    bag, wall = run(scenario, out_dir)
    summary = summarise(scenario, bag, out_dir, wall)
    for k, v in (summary.get('metrics') or {}).items():
        print(f'  {k}: {v}')
    print(f"{scenario['duration']:g} s simulated in {wall:.1f} s wall")
    print(out_dir)
    return 0


if __name__ == '__main__':
    sys.exit(main())
