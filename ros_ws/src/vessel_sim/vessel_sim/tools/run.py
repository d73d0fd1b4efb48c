"""scripts/run: bring up a scenario's node graph, record it, and write summary.json and plots.

    scripts/run [SCENARIO] [--out DIR] [--set key=value ...] [--library] [--external-nodes]
        [--list]

Processes, each started as `ros2 run` would (tools/ros2run.py): the plant with every vessel of
the world and the recorder (in the plant's process, taking its outputs without DDS), and the
scenario's controllers (one container). This process publishes the
scenario's setpoints (transient local, stamped with their activation time) and takes part in the
lockstep start-up as their publisher; the plant starts once every participant is ready
(docs/lockstep.md) and runs its duration, then exits once its bag is closed; the others are
stopped with SIGINT while the metrics and plots are computed from the bag. With --library the
same closed loop runs without ROS in this process (runtime/library.py) and writes the same bag.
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
import threading
import time

import yaml

from .. import registry
from ..scenario import list_scenarios, load_scenario, namespace, node_name, node_parameters, \
    ros_value, to_file, vessel_parameters, vessel_view, world_parameters
from .progress import Progress, sim_time_path, watch_ticks
from .ros2run import executable_path

DEFAULT_SCENARIO = 'rov_station_keeping'
RUNNER = 'scenario_runner'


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
    """The child processes of one run, their logs, and an orderly shutdown. A thread waits for
    each process to exit (without reaping it: Popen does), so that its exit wakes at once
    whatever waits for it: no polling."""

    def __init__(self, out_dir):
        self.out_dir = out_dir
        self.procs = []
        self._exited = {}           # pid -> Event set when the process has exited
        self._interrupted = set()   # pids sent SIGINT
        self._lock = threading.Lock()
        self._wake = None           # while spin() runs: wakes its executor

    def start(self, label, package, executable, args):
        log = open(os.path.join(self.out_dir, 'logs', f'{label}.log'), 'w')
        cmd = [executable_path(package, executable)] + args
        log.write(' '.join(cmd) + '\n')
        log.flush()
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
        self.procs.append((label, proc, log))
        self._exited[proc.pid] = threading.Event()
        threading.Thread(target=self._watch, args=(proc.pid,), daemon=True).start()
        return proc

    def _watch(self, pid):
        try:
            os.waitid(os.P_PID, pid, os.WEXITED | os.WNOWAIT)
        except ChildProcessError:       # already reaped by a poll()
            pass
        self._exited[pid].set()
        with self._lock:
            if self._wake is not None:
                self._wake()

    def spin(self, executor, proc):
        """Spin `executor` until `proc` exits or another process fails."""
        with self._lock:
            self._wake = lambda: executor.create_task(_nothing)   # wakes its spin_once
        try:
            while proc.poll() is None and not self.failed():
                executor.spin_once(timeout_sec=1.0)     # (no timeout: the EventsExecutor spins)
        finally:
            with self._lock:
                self._wake = None

    def interrupt(self):
        """SIGINT to every process still running (a node's clean shutdown), once: they shut
        down in parallel."""
        for _, proc, _ in self.procs:
            if proc.pid not in self._interrupted and proc.poll() is None:
                proc.send_signal(signal.SIGINT)
                self._interrupted.add(proc.pid)

    def stop(self, timeout=10.0):
        """interrupt(), then wait for each, killing any still running after `timeout`."""
        self.interrupt()
        deadline = time.monotonic() + timeout
        for _, proc, log in self.procs:
            if not self._exited[proc.pid].wait(max(0.0, deadline - time.monotonic())):
                proc.kill()
            proc.wait()
            log.close()

    def failed(self):
        return [(label, p.returncode) for label, p, _ in self.procs
                if p.poll() is not None and p.returncode not in (0, -2)]

    def error_line(self, label):
        """What a process that failed said last: its one-line error (a bad parameter), else
        the last line of its log."""
        with open(os.path.join(self.out_dir, 'logs', f'{label}.log')) as f:
            lines = [line.strip() for line in f.read().splitlines()[1:] if line.strip()]
        named = [line for line in lines if 'invalid parameter' in line]
        return (named or lines or [''])[-1]


def _nothing():
    pass


class SetpointPublisher:
    """The scenario's setpoints, published once on transient-local topics and kept alive for
    the run; a lockstep participant that never ticks (nodes/static_participant.py), so that
    every controller holds them before t = 0."""

    def __init__(self, node, world):
        from rclpy.event_handler import PublisherEventCallbacks
        from ..nodes.common import LATCHED
        from ..nodes.static_participant import StaticParticipant
        from ..runtime.cdr import serialize
        from ..runtime.setpoints import setpoint_messages
        self.participant = StaticParticipant(node)
        events = PublisherEventCallbacks(matched=self.participant.evaluate)
        self.pubs = {}
        for topic, msg_type, msg in setpoint_messages(world):
            if topic not in self.pubs:
                self.pubs[topic] = node.create_publisher(msg_type, topic, LATCHED,
                                                         event_callbacks=events)
            self.pubs[topic].publish(serialize(msg))
            self.participant.published(topic, self.pubs[topic])
        for v in world['vessels']:
            self.participant.join(namespace(v))


def participants(world):
    names = [f'{namespace(v)}/{node_name(n)}' for v in world['vessels'] for n in v['nodes']]
    return names + ['/recorder', '/' + RUNNER]


def write_plant_params(world, path, expected=None, bag=None):
    """The plant's params file: the world node's section and one per vessel node; `expected`:
    the participants to wait for (default: the scenario's nodes, the recorder, the runner);
    `bag`: record everything there, by a recorder in the plant's process (its section)."""
    expected = participants(world) if expected is None else expected
    sections = {'/plant': {'ros__parameters': world_parameters(world, expected)}}
    for v in world['vessels']:
        sections[f'{namespace(v)}/plant'] = {'ros__parameters': vessel_parameters(v)}
    if bag is not None:
        sections['/plant']['ros__parameters']['record'] = True
        sections['/recorder'] = {'ros__parameters': recorder_parameters(
            bag, [namespace(v) for v in world['vessels']])}
    with open(path, 'w') as f:
        yaml.safe_dump(sections, f, sort_keys=False)
    return path


def write_container_params(world, path):
    """The params file of the container hosting every controller of the world (one process,
    nodes/container.py): the list, and each node's section."""
    entries, sections = [], {}
    for v in world['vessels']:
        for n in v['nodes']:
            entries.append(f"{n['package']}/{n['executable']}@{namespace(v)}"
                           + (f":{n['name']}" if n.get('name') else ''))
            sections[f'{namespace(v)}/{node_name(n)}'] = {
                'ros__parameters': node_parameters(world, n, v)}
    with open(path, 'w') as f:
        yaml.safe_dump({'/container': {'ros__parameters': {'participants': entries}},
                        **sections}, f, sort_keys=False)
    return path


def recorder_parameters(bag, namespaces):
    """The recorder of a run: everything, into `bag`, in the lockstep start-up."""
    return {'output': bag, 'all': True, 'lockstep': True, 'lockstep_namespaces': list(namespaces)}


def recorder_args(out_dir, namespaces):
    """A recorder process's arguments (the player's runs: no plant to host it)."""
    return ros_args('/', recorder_parameters(os.path.join(out_dir, 'bag'), namespaces))


def run(world, out_dir, graph, external_nodes=False, plant_up=None):
    """Run the world's graph in `graph` (a Graph of out_dir), until the plant has finished and
    closed its bag; the others are then sent SIGINT (graph.stop() waits for them).
    `external_nodes`: the controllers are started elsewhere (another host), so they are waited
    for but not started here; `plant_up()`: called once the plant has started up (its first
    lockstep announcement)."""
    os.makedirs(os.path.join(out_dir, 'logs'), exist_ok=True)
    with open(os.path.join(out_dir, 'scenario.yaml'), 'w') as f:
        yaml.safe_dump(to_file(world), f, sort_keys=False)
    wall0 = time.monotonic()
    # The processes first, this one's own ROS set-up while they start: the plant's start-up
    # (imports, the models' compiled equations) is the longest path of a short run.
    params = write_plant_params(world, os.path.join(out_dir, 'logs', 'plant_params.yaml'),
                                bag=os.path.join(out_dir, 'bag'))
    plant = graph.start('plant', 'vessel_sim', 'plant', ['--ros-args', '--params-file', params])
    if any(v['nodes'] for v in world['vessels']) and not external_nodes:
        params = write_container_params(world, os.path.join(out_dir, 'logs',
                                                            'controllers_params.yaml'))
        graph.start('controllers', 'vessel_sim', 'container',
                    ['--ros-args', '--params-file', params])
    import rclpy
    from ..nodes.common import make_executor, ros_init
    ros_init()
    node = rclpy.create_node(RUNNER)
    executor = make_executor()
    executor.add_node(node)
    progress = Progress(world['duration'], record=sim_time_path(out_dir))
    try:
        SetpointPublisher(node, world)
        watch_ticks(node, [namespace(v) for v in world['vessels']], progress, plant_up)
        graph.spin(executor, plant)
        failed = graph.failed()
        wall = time.monotonic() - wall0
    finally:
        progress.close()
        graph.interrupt()
        executor.shutdown()     # it holds the node: this frees the DDS participant now
        node.destroy_node()
        rclpy.try_shutdown()
        del executor            # and with it a wake-up task left queued, while Python is whole
    if failed:
        for label, code in failed:
            print(f'{label} exited with code {code}: {graph.error_line(label)}\n'
                  f'  (log: {out_dir}/logs/{label}.log)', file=sys.stderr)
        raise SystemExit(1)
    return os.path.join(out_dir, 'bag'), wall


def run_and_summarise(world, out_dir, external_nodes=False):
    """run(), then summarise() from its bag while the other processes shut down; returns
    (summary, wall). What the summary imports (matplotlib: half a second) loads in a thread
    once the plant has started up: before, the three processes' start-up takes both cores;
    after, the plant loads its compiled equations on one."""
    modules = ['vessel_sim.bag.series'] + [ref.split(':')[0] for v in world['vessels']
                                           for ref in (v['metrics'], v['plots']) if ref]
    preload = threading.Thread(target=lambda: [importlib.import_module(m) for m in modules],
                               daemon=True)
    graph = Graph(out_dir)
    try:
        bag, wall = run(world, out_dir, graph, external_nodes, plant_up=preload.start)
        from ..bag.series import read_series
        return summarise(world, read_series(bag), out_dir, wall), wall
    finally:
        graph.stop()


def run_library(world, out_dir, bag=True, deadline=None, show_progress=True):
    """The world's closed loop in this process (runtime/library.py); returns (series, wall):
    its measures' columns as recorded in memory (bag/columns.py), and the wall time. Its
    simulated time goes to the terminal (`show_progress`) and to out_dir/logs/sim_time."""
    from ..bag.columns import Columns
    from ..runtime import library
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, 'scenario.yaml'), 'w') as f:
        yaml.safe_dump(to_file(world), f, sort_keys=False)
    wall0 = time.monotonic()
    columns = Columns()
    progress = Progress(world['duration'], show=show_progress, record=sim_time_path(out_dir))
    try:
        library.run(world, out_dir, bag=bag, columns=columns, deadline=deadline,
                    progress=lambda t_ns: progress.update(t_ns * 1e-9))
    finally:
        progress.close()
    return columns.series(), time.monotonic() - wall0


def summarise(world, series, out_dir, wall, plots=True):
    """out_dir/summary.json (and the plots, unless `plots` is false) of a run's series."""
    os.makedirs(out_dir, exist_ok=True)
    summary = {'scenario': world['name'], 'duration_s': world['duration'], 'seed': world['seed'],
               'wall_time_s': round(wall, 2),
               'real_time_factor': round(world['duration'] / wall, 2) if wall > 0 else None,
               'vessels': {}}
    made = []
    for v in world['vessels']:
        view = vessel_view(world, v)
        entry = {'vessel': v['vessel']}
        if v['metrics']:
            entry['metrics'] = _call('metrics', v['metrics'], series, view)
        if v['plots'] and plots:    # a world of several: each vessel's plots in its folder
            where = out_dir if len(world['vessels']) == 1 else os.path.join(out_dir, v['name'])
            os.makedirs(where, exist_ok=True)
            made += _call('plots', v['plots'], series, view, where)
        summary['vessels'][v['name']] = entry
    if len(world['vessels']) == 1:       # the single-vessel format: its measures at the top
        only = summary['vessels'][world['vessels'][0]['name']]
        summary['vessel'] = only['vessel']
        summary['metrics'] = only.get('metrics')
    summary['plots'] = [os.path.relpath(p, out_dir) for p in made]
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


def _call(key, ref, *args):
    """The function a scenario's `key` (metrics, plots) names, 'module:function', called."""
    return registry.resolve(ref, key)(*args)


def main(argv=None):
    ap = argparse.ArgumentParser(prog='scripts/run', description=__doc__.split('\n')[0])
    ap.add_argument('scenario', nargs='?', default=DEFAULT_SCENARIO)
    ap.add_argument('--out', help='output directory (default runs/<scenario>-<time>)')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE',
                    help='override a scenario entry, e.g. duration=30 or model.mass_surge=110')
    ap.add_argument('--library', action='store_true',
                    help='run the closed loop without ROS, in this process (the same bag)')
    ap.add_argument('--external-nodes', action='store_true',
                    help="the scenario's controllers run elsewhere (another host): wait for "
                         'them, do not start them')
    ap.add_argument('--list', action='store_true', help='list the scenarios and exit')
    a = ap.parse_args(argv)
    if a.list:
        for name, text in list_scenarios().items():
            print(f'{name:45s} {text}')
        return 0
    try:
        world = load_scenario(a.scenario, a.set)
    except (FileNotFoundError, ValueError) as e:
        print(f'scripts/run: {e}', file=sys.stderr)
        return 2
    stamp = datetime.datetime.now().strftime('%Y%m%d-%H%M%S')
    out_dir = os.path.abspath(a.out or os.path.join('runs', f"{world['name']}-{stamp}"))
    os.makedirs(out_dir, exist_ok=True)
    if a.library:
        series, wall = run_library(world, out_dir)
        summary = summarise(world, series, out_dir, wall)
    else:
        summary, wall = run_and_summarise(world, out_dir, a.external_nodes)
    for name, entry in summary['vessels'].items():
        prefix = f'{name}.' if len(summary['vessels']) > 1 else ''
        for k, v in (entry.get('metrics') or {}).items():
            print(f'  {prefix}{k}: {v}')
    print(f"{world['duration']:g} s simulated in {wall:.1f} s wall")
    print(out_dir)
    return 0


def exit_now(code):
    """End the process once everything is written and closed: without the interpreter's
    teardown (matplotlib's, numpy's modules) and the exit handler of Fast DDS, whose
    DomainParticipantFactory destructor sleeps 100 ms; neither has anything left to do."""
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


if __name__ == '__main__':
    try:
        status = main()
    except SystemExit as stop:       # a failed run, its processes stopped and reported
        status = stop.code
    exit_now(status if isinstance(status, int) else 1)
