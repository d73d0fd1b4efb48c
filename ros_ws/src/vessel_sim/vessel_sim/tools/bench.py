"""scripts/bench: figures, printed, never asserted.

    scripts/bench [--quick]
        [--only baseline,models,library,graphs,jitter,fleet,startup,campaign,memory,validate,more]

- the messaging baseline: a bare rclpy publish -> echo in another process -> receive round
  trip, with the standard executor and with the EventsExecutor, in the same run;
- each model's cost per RK4 step and its library-mode real-time factor (no ROS: the step, the
  sensors due, a command at the control rate);
- each vessel's full graph in lockstep (plant, controllers, recorder: `scripts/run`), its plant
  step rate as a ratio to the bare round-trip rate of the same run;
- realtime mode: period of the 100 Hz topics (IMU, /clock) under the full ROV graph, from their
  arrival times in a probe node, beside a bare Python loop sleeping to the same deadlines;
- the fleet: `rov_fleet_10` (ten ROVs in one world) in lockstep, and whether every vessel's
  topics were recorded;
- start-up: the wall time of a 0.5 s scenario, plots included;
- campaign scaling: one 20-case library campaign on 1 and on 2 local Dask workers, the wall
  time ratio, and whether both give the same results;
- the ROS-free loop, memory and the full validation: tools/bench_library.py;
- further figures from scripts/bench_models/*.py (each a `bench()` returning rows).
"""
import argparse
import glob
import importlib.util
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np

from .. import registry
from . import bench_library

ECHO = r'''
import sys
import rclpy
from rosgraph_msgs.msg import Clock
from vessel_sim.nodes.common import ros_init, spin_until_shutdown
ros_init()
n = rclpy.create_node("bench_echo")
pub = n.create_publisher(Clock, "bench/pong", 10)
n.create_subscription(Clock, "bench/ping", lambda m: pub.publish(m), 10)
if sys.argv[1] == 'events':
    try:
        spin_until_shutdown(n)
    except Exception:
        pass
else:
    from rclpy.executors import SingleThreadedExecutor
    ex = SingleThreadedExecutor()
    ex.add_node(n)
    while rclpy.ok():
        try:
            ex.spin_once(timeout_sec=0.1)
        except Exception:
            break
'''

DONE = re.compile(r'done: ([\d.]+) s simulated in ([\d.]+) s wall')


def root():
    return os.environ.get('VESSEL_ROOT', os.getcwd())


def rclpy_round_trip(kind, n=2000):
    """Round trips per second between this process and an echo process (Clock messages), both
    with the executor `kind` ('standard' or 'events')."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rosgraph_msgs.msg import Clock
    from ..nodes.common import make_executor, ros_init
    echo = subprocess.Popen([sys.executable, '-c', ECHO, kind], stderr=subprocess.DEVNULL)
    ros_init()
    node = rclpy.create_node('bench_ping')
    got = []
    pub = node.create_publisher(Clock, 'bench/ping', 10)
    node.create_subscription(Clock, 'bench/pong', lambda m: got.append(m), 10)
    ex = make_executor() if kind == 'events' else SingleThreadedExecutor()
    ex.add_node(node)
    try:
        deadline = time.monotonic() + 20.0
        while pub.get_subscription_count() == 0 or node.count_publishers('bench/pong') == 0:
            ex.spin_once(timeout_sec=0.05)
            if time.monotonic() > deadline:
                return None
        for _ in range(20):    # warm-up: the first samples pay for matching
            ex.spin_once(timeout_sec=0.05)
        msg = Clock()
        t0 = time.perf_counter()
        for i in range(n):
            msg.clock.nanosec = i
            before = len(got)
            pub.publish(msg)
            while len(got) == before:
                ex.spin_once(timeout_sec=1.0)
        return n / (time.perf_counter() - t0)
    finally:
        node.destroy_node()
        rclpy.shutdown()
        echo.terminate()
        echo.wait()


def model_costs(vessel, initial, control_rate, steps=2000):
    """(us per RK4 step, library real-time factor with sensors and commands at control_rate)."""
    from ..simulation import Simulation
    sim = Simulation.from_config(vessel, seed=1, initial=initial)
    for _ in range(10):
        sim.step()
    t0 = time.perf_counter()
    for _ in range(steps):
        sim.step()
    per_step = (time.perf_counter() - t0) / steps
    every = max(1, int(round(1.0 / control_rate / sim.dt)))
    cmd = {k: v.copy() for k, v in sim.cmd.items()}
    t0 = time.perf_counter()
    for k in range(steps):
        sim.sample_sensors()
        if k % every == 0:
            sim.set_command(cmd)
        sim.step()
    library = (time.perf_counter() - t0) / steps
    return per_step * 1e6, sim.dt / library, sim.dt


def run_scenario(name, sets, out):
    """Plant (sim s, wall s) from its log, and the runner's wall time with setup and plots."""
    t0 = time.monotonic()
    subprocess.run([os.path.join(root(), 'scripts', 'run'), name, '--out', out,
                    *sum((['--set', s] for s in sets), [])], check=True,
                   stdout=subprocess.DEVNULL)
    total = time.monotonic() - t0
    with open(os.path.join(out, 'logs', 'plant.log')) as f:
        sim_s, wall = map(float, DONE.search(f.read()).groups())
    return sim_s, wall, total


def graph_rates(rtt, vessels):
    """Each graph's real-time factor, and its CPU per simulated second (all its processes,
    the start-up of a 0.5 s run subtracted): the cores divided by that bound the factor."""
    print('== full graphs, lockstep (scripts/run: plant + controllers + recorder)')
    cores = os.cpu_count()
    for vessel in vessels:
        ref = registry.vessel(vessel).reference
        name, sets = ref.scenario, [f'duration={ref.bench:g}', 'metrics=null', 'plots=null']
        with tempfile.TemporaryDirectory() as out:
            cpu0 = _children_cpu()
            sim_s, wall, total = run_scenario(name, sets, out)
            cpu = _children_cpu() - cpu0
            with open(os.path.join(out, 'scenario.yaml')) as f:
                import yaml
                dt = yaml.safe_load(f).get('dt') or _default_dt(vessel)
        with tempfile.TemporaryDirectory() as out:
            cpu0 = _children_cpu()
            short, _, _ = run_scenario(name, sets + ['duration=0.5'], out)
            start_cpu = _children_cpu() - cpu0
        per_sim_s = (cpu - start_cpu) / (sim_s - short)
        steps = sim_s / dt / wall
        print(f'{vessel} ({name}, {sim_s:g} s): real-time factor {sim_s / wall:.1f}x, '
              f'{steps:.0f} plant steps/s' + (f' = {steps / rtt:.2f} x the bare round-trip rate'
                                              if rtt else '') + f' ({total:.1f} s with start-up)'
              f'; CPU {per_sim_s * 1e3:.0f} ms per simulated s, so at most '
              f'{cores / per_sim_s:.1f}x on {cores} cores')


def _default_dt(vessel):
    return registry.model_class(vessel).default_dt


def period_stats(times):
    """p50, p99, max of the periods [ms] and when the longest one ended [s from the first]."""
    t = np.asarray(times)
    p = np.diff(t) * 1e3
    return np.percentile(p, 50), np.percentile(p, 99), p.max(), t[np.argmax(p) + 1] - t[0]


def bare_loop_periods(duration, period=0.01):
    """Wall times of a bare Python loop sleeping to absolute deadlines (the plant's pacing
    without the plant): what this machine gives at best."""
    out, t0 = [], time.perf_counter()
    for k in range(1, int(duration / period) + 1):
        delay = t0 + k * period - time.perf_counter()
        if delay > 0:
            time.sleep(delay)
        out.append(time.perf_counter())
    return out


def jitter_line(label, times, nominal_ms=10.0):
    p = np.diff(np.asarray(times)) * 1e3
    dev = np.abs(p - nominal_ms)
    return (f'{label}: {len(times)} periods, p50 {np.percentile(p, 50):.2f} ms, p99 '
            f'{np.percentile(p, 99):.2f} ms, max {p.max():.2f} ms; |period - {nominal_ms:g} ms| '
            f'p99 {np.percentile(dev, 99):.2f} ms, max {dev.max():.2f} ms')


def realtime_jitter(duration=20.0):
    """Arrival-time periods of the 100 Hz topics while the ROV graph runs in realtime mode,
    beside the bare loop."""
    import rclpy
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import Imu
    from ..nodes.common import CLOCK_QOS, RELIABLE, make_executor, ros_init
    print(f'== realtime mode, full ROV graph ({duration:g} s): period of the 100 Hz topics '
          '(arrival in a probe node), and a bare Python sleep loop')
    print(jitter_line('bare loop (this process, 10 ms deadlines)', bare_loop_periods(duration)))
    ros_init()
    node = rclpy.create_node('bench_probe')
    arrivals = {'/rov/imu/data': [], '/clock': []}
    node.create_subscription(Imu, '/rov/imu/data',
                             lambda m: arrivals['/rov/imu/data'].append(time.perf_counter()),
                             RELIABLE, raw=True)
    node.create_subscription(Clock, '/clock',
                             lambda m: arrivals['/clock'].append(time.perf_counter()), CLOCK_QOS,
                             raw=True)
    ex = make_executor()
    ex.add_node(node)
    with tempfile.TemporaryDirectory() as out:
        proc = subprocess.Popen(
            [os.path.join(root(), 'scripts', 'run'), 'rov_station_keeping', '--out', out,
             '--set', 'mode=realtime', '--set', f'duration={duration}',
             '--set', 'metrics=null', '--set', 'plots=null'],
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        while proc.poll() is None:
            ex.spin_once(timeout_sec=0.01)
    node.destroy_node()
    rclpy.shutdown()
    for topic, times in arrivals.items():
        if len(times) < 100:
            print(f'{topic}: only {len(times)} messages received')
            continue
        print(jitter_line(topic, times[50:]))          # after start-up


def fleet(duration=60.0):
    """rov_fleet_10 in lockstep: real-time factor, and every vessel's topics in the bag."""
    from ..bag.reader import Bag
    print(f'== fleet: rov_fleet_10 (ten ROVs, one world, lockstep, {duration:g} s), '
          f'{os.cpu_count()} cores')
    with tempfile.TemporaryDirectory() as out:
        cpu0 = _children_cpu()
        sim_s, wall, total = run_scenario('rov_fleet_10', [f'duration={duration}'], out)
        cpu = _children_cpu() - cpu0
        counts = {}
        for _, topic, _ in Bag(os.path.join(out, 'bag')).messages():
            counts[topic] = counts.get(topic, 0) + 1
    imu = [counts.get(f'/rov{i}/imu/data', 0) for i in range(1, 11)]
    cmds = [counts.get(f'/rov{i}/cmd/thrusters', 0) for i in range(1, 11)]
    full = all(n == int(round(duration * 100)) + 1 for n in imu) and \
        all(n == int(round(duration * 10)) + 1 for n in cmds)
    print(f'rov_fleet_10: real-time factor {sim_s / wall:.2f}x ({10 * sim_s / wall:.1f} '
          f'vessel-seconds per second), {total:.1f} s with start-up, CPU {cpu / total:.2f} cores; '
          f'every vessel recorded in full: {"yes" if full else f"no (imu {imu}, cmd {cmds})"}')


def startup():
    """The wall time of a 0.5 s scenario through scripts/run (start-up and shutdown dominate):
    the set-up check, the graph, the summary and its plots included."""
    print('== start-up: scripts/run rov_station_keeping --set duration=0.5 '
          '(the set-up check, the graph and the plots included)')
    times = []
    for _ in range(3):
        with tempfile.TemporaryDirectory() as out:
            t0 = time.monotonic()
            subprocess.run([os.path.join(root(), 'scripts', 'run'), 'rov_station_keeping',
                            '--out', out, '--set', 'duration=0.5'], check=True,
                           stdout=subprocess.DEVNULL)
            times.append(time.monotonic() - t0)
    spread = ', '.join(f'{t:.2f}' for t in times)
    print(f'0.5 s scenario, set-up check included: {min(times):.2f} s wall (best of 3; {spread})')


CAMPAIGN = ['rov_station_keeping', '--library', '--seeds', '1-20', '--set', 'duration=30',
            '--set', 'plots=null']


def campaign_scaling():
    """The same 20-case library campaign on 1 and on 2 workers: wall times, their ratio, and
    whether every case's measures are equal."""
    import pandas as pd
    print('== campaign: 20 library cases of rov_station_keeping (30 s each), 1 and 2 workers')
    walls, rows = {}, {}
    with tempfile.TemporaryDirectory() as tmp:
        for workers in (1, 2):
            out = os.path.join(tmp, f'w{workers}')
            t0 = time.monotonic()
            subprocess.run([os.path.join(root(), 'scripts', 'campaign'), *CAMPAIGN,
                            '--workers', str(workers), '--out', out], check=True,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            walls[workers] = time.monotonic() - t0
            rows[workers] = pd.read_csv(os.path.join(out, 'results.csv')).sort_values('case')
    measures = [c for c in rows[1].columns if c not in ('wall_s', 'host', 'log_tail')]
    same = rows[1][measures].reset_index(drop=True).equals(
        rows[2][measures].reset_index(drop=True))
    print(f'1 worker {walls[1]:.1f} s, 2 workers {walls[2]:.1f} s: ratio '
          f'{walls[2] / walls[1]:.2f}; same results: {"yes" if same else "no"} '
          f'({len(rows[1])} cases, {len(measures)} columns compared)')


def _children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def extra_benches():
    rows = []
    for path in sorted(glob.glob(os.path.join(root(), 'scripts', 'bench_models', '*.py'))):
        spec = importlib.util.spec_from_file_location(os.path.basename(path)[:-3], path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        result = mod.bench()
        rows.extend(result if isinstance(result, list) else [result])
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(prog='scripts/bench', description=__doc__.split('\n')[0])
    ap.add_argument('--only', default='baseline,models,library,graphs,jitter,fleet,startup,'
                    'campaign,memory,validate,more', help='comma-separated sections')
    ap.add_argument('--quick', action='store_true', help='the ROV only, a shorter fleet run')
    a = ap.parse_args(argv)
    parts = set(a.only.split(','))
    vessels = ['rov'] if a.quick else list(registry.names())
    rtt = None
    if parts & {'baseline', 'graphs'}:
        print('== messaging baseline: bare rclpy round trip (2 processes, Clock msg)')
        for kind in ('standard', 'events'):
            value = rclpy_round_trip(kind)
            print(f'{kind} executor: {value:.0f} round trips/s' if value else
                  f'{kind} executor: echo process not discovered')
            rtt = value or rtt
    if 'models' in parts:
        print('== models, library mode (no ROS)')
        for vessel in vessels:
            ref = registry.vessel(vessel).reference
            us, rtf, dt = model_costs(vessel, ref.initial, ref.control_rate)
            print(f'{vessel}: {us:.1f} us per RK4 step (dt {dt:g} s); with sensors and '
                  f'commands at {ref.control_rate:g} Hz: real-time factor {rtf:.0f}x')
    if 'library' in parts:
        bench_library.library_section(vessels)
    if 'graphs' in parts:
        graph_rates(rtt, vessels)
    if 'jitter' in parts:
        realtime_jitter()
    if 'fleet' in parts:
        fleet(10.0 if a.quick else 60.0)
    if 'startup' in parts:
        startup()
    if 'campaign' in parts:
        campaign_scaling()
    if 'memory' in parts:
        bench_library.memory_section()
    if 'validate' in parts:
        bench_library.validate_section()
    if 'more' in parts:
        rows = extra_benches()
        if rows:
            print('== more')
            for label, value in rows:
                print(f'{label}: {value}')


if __name__ == '__main__':
    main()
