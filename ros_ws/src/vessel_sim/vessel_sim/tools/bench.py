"""scripts/bench: figures, printed, never asserted.

    scripts/bench [--quick] [--only baseline,models,graphs,jitter,scaling,more]

- the messaging baseline: a bare rclpy publish -> echo in another process -> receive round trip;
- each model's cost per RK4 step and its library-mode real-time factor (no ROS: the step, the
  sensors due, a command at the control rate);
- each vessel's full graph in lockstep (plant, controllers, recorder: `scripts/run`), its plant
  step rate as a ratio to the bare round-trip rate of the same run;
- realtime mode: period jitter of the 100 Hz topics (IMU, /clock) under the full ROV graph,
  from their arrival times in a probe node;
- scaling: 1, 4 and 10 ROVs (plant + station keeping + allocator each, separate namespaces,
  one recorder) in one graph: real-time factor and CPU;
- further figures from scripts/bench_models/*.py (each a `bench()` returning rows).
"""
import argparse
import glob
import importlib.util
import json
import os
import re
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np

ECHO = r'''
import rclpy
from rclpy.executors import ExternalShutdownException
from rosgraph_msgs.msg import Clock
rclpy.init()
n = rclpy.create_node("bench_echo")
pub = n.create_publisher(Clock, "bench/pong", 10)
n.create_subscription(Clock, "bench/ping", lambda m: pub.publish(m), 10)
try:
    rclpy.spin(n)
except (KeyboardInterrupt, ExternalShutdownException):
    pass
'''

# vessel: (scenario, its --set overrides, library-mode initial state, control rate [Hz])
GRAPHS = {
    'rov': ('rov_station_keeping', ['duration=30'], {'down': 5.0}, 10.0),
    'submarine': ('submarine_s9_depth_keeping', ['duration=30'], {}, 10.0),
    'ship': ('ship_heading_30stbd_22kn', ['duration=60'], {'u': 11.3}, 5.0),
    'hydrofoil': ('hydrofoil_s1_height_step_up', ['duration=10'], {}, 40.0),
}
DONE = re.compile(r'done: ([\d.]+) s simulated in ([\d.]+) s wall')


def root():
    return os.environ.get('VESSEL_ROOT', os.getcwd())


def rclpy_round_trip(n=2000):
    """Round trips per second between this process and an echo process (Clock messages)."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rosgraph_msgs.msg import Clock
    echo = subprocess.Popen([sys.executable, '-c', ECHO], stderr=subprocess.DEVNULL)
    rclpy.init()
    node = rclpy.create_node('bench_ping')
    got = []
    pub = node.create_publisher(Clock, 'bench/ping', 10)
    node.create_subscription(Clock, 'bench/pong', lambda m: got.append(m), 10)
    ex = SingleThreadedExecutor()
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
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    total = time.monotonic() - t0
    with open(os.path.join(out, 'logs', 'plant.log')) as f:
        sim_s, wall = map(float, DONE.search(f.read()).groups())
    return sim_s, wall, total


def graph_rates(rtt, vessels):
    print('== full graphs, lockstep (scripts/run: plant + controllers + recorder)')
    for vessel in vessels:
        name, sets, _, _ = GRAPHS[vessel]
        with tempfile.TemporaryDirectory() as out:
            sim_s, wall, total = run_scenario(name, sets + ['metrics=null', 'plots=null'], out)
            with open(os.path.join(out, 'scenario.yaml')) as f:
                import yaml
                dt = yaml.safe_load(f).get('dt') or _default_dt(vessel)
        steps = sim_s / dt / wall
        print(f'{vessel} ({name}, {sim_s:g} s): real-time factor {sim_s / wall:.1f}x, '
              f'{steps:.0f} plant steps/s' + (f' = {steps / rtt:.2f} x the bare round-trip rate'
                                              if rtt else '') + f' ({total:.1f} s with start-up)')


def _default_dt(vessel):
    from ..models import model_class
    return model_class(vessel).default_dt


def period_stats(times):
    """p50, p99, max of the periods [ms] and when the longest one ended [s from the first]."""
    t = np.asarray(times)
    p = np.diff(t) * 1e3
    return np.percentile(p, 50), np.percentile(p, 99), p.max(), t[np.argmax(p) + 1] - t[0]


def realtime_jitter(duration=20.0):
    """Arrival-time periods of the 100 Hz topics while the ROV graph runs in realtime mode."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import Imu
    from ..nodes.common import CLOCK_QOS, RELIABLE
    print(f'== realtime mode, full ROV graph ({duration:g} s): period of the 100 Hz topics '
          '(arrival in a probe node)')
    rclpy.init()
    node = rclpy.create_node('bench_probe')
    arrivals = {'/rov/imu/data': [], '/clock': []}
    node.create_subscription(Imu, '/rov/imu/data',
                             lambda m: arrivals['/rov/imu/data'].append(time.perf_counter()),
                             RELIABLE)
    node.create_subscription(Clock, '/clock',
                             lambda m: arrivals['/clock'].append(time.perf_counter()), CLOCK_QOS)
    ex = SingleThreadedExecutor()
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
        p50, p99, worst, when = period_stats(times[50:])     # after start-up
        print(f'{topic}: {len(times)} messages, period p50 {p50:.2f} ms, p99 {p99:.2f} ms, '
              f'max {worst:.2f} ms {when:.1f} s in (nominal 10 ms)')


def scaling(counts=(1, 4, 10), duration=10.0):
    """n ROVs in one graph, each plant in lockstep with its own two controllers."""
    import rclpy
    from geometry_msgs.msg import PoseStamped
    from vessel_control.nodes.controller import SETPOINT_QOS
    from .ros2run import executable_path
    from .run import stop_process
    print(f'== scaling: n ROVs in one graph (plant + station keeping + allocator each, one '
          f'recorder), lockstep, {duration:g} s each, {os.cpu_count()} cores')
    env_text = json.dumps({'current': {'speed': 0.3, 'direction': 1.5707963},
                           'seabed_depth': 15.0})
    for n in counts:
        rclpy.init()
        node = rclpy.create_node('bench_scaling')
        procs, logs = [], []
        with tempfile.TemporaryDirectory() as out:
            def start(pkg, exe, ns, params, label):
                log = open(os.path.join(out, f'{label}.log'), 'w+')
                args = [executable_path(pkg, exe), '--ros-args', '-r', f'__ns:={ns}']
                for k, v in params.items():
                    args += ['-p', f'{k}:={v}']
                procs.append(subprocess.Popen(args, stdout=log, stderr=subprocess.STDOUT,
                                              stdin=subprocess.DEVNULL))
                logs.append(log)
            cpu0 = _children_cpu()
            pubs = []
            start('vessel_sim', 'recorder', '/', {'output': os.path.join(out, 'bag'),
                                                  'all': 'true', 'use_sim_time': 'true'}, 'rec')
            for i in range(n):
                ns = f'/rov{i}'
                pub = node.create_publisher(PoseStamped, f'{ns}/setpoint/pose', SETPOINT_QOS)
                sp = PoseStamped()
                sp.header.frame_id = 'odom'
                sp.pose.position.z = -5.0
                sp.pose.orientation.z = sp.pose.orientation.w = 0.7071067811865476
                pub.publish(sp)
                pubs.append(pub)
                start('vessel_control', 'station_keeping', ns, {'rate': 10.0}, f'sk{i}')
                start('vessel_control', 'thrust_allocator', ns, {'rate': 10.0}, f'ta{i}')
            deadline = time.monotonic() + 120.0
            while time.monotonic() < deadline and not all(
                    node.count_publishers(f'/rov{i}/cmd/thrusters') for i in range(n)):
                rclpy.spin_once(node, timeout_sec=0.1)
            wall0 = time.monotonic()
            plants = len(procs)
            for i in range(n):
                start('vessel_sim', 'plant', f'/rov{i}', {
                    'vessel': 'rov', 'duration': duration, 'lockstep_topics': 'cmd/thrusters',
                    'initial.down': 5.0, 'environment': f"'{env_text}'",
                    'startup_timeout': 120.0}, f'plant{i}')
            while any(p.poll() is None for p in procs[plants:]):
                rclpy.spin_once(node, timeout_sec=0.1)
            wall = time.monotonic() - wall0
            for p in procs:
                stop_process(p, timeout=20)
            cpu = _children_cpu() - cpu0
            rtfs = []
            for log in logs[plants:]:
                log.seek(0)
                m = DONE.search(log.read())
                if m:
                    sim_s, w = map(float, m.groups())
                    rtfs.append(sim_s / w)
            for log in logs:
                log.close()
        node.destroy_node()
        rclpy.shutdown()
        if len(rtfs) < n:
            print(f'{n} ROVs: only {len(rtfs)} plants finished')
            continue
        print(f'{n:2d} ROVs: real-time factor per vessel {np.mean(rtfs):.2f}x '
              f'(min {min(rtfs):.2f}x), all {n * duration:g} vessel-seconds in {wall:.1f} s '
              f'wall from the plants\' start = {n * duration / wall:.2f}x aggregate; CPU '
              f'{cpu:.1f} s ({cpu / wall:.2f} cores, {cpu / (n * duration):.2f} CPU s per '
              f'vessel-second, start-up included)')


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
    ap.add_argument('--only', default='baseline,models,graphs,jitter,scaling,more',
                    help='comma-separated sections')
    ap.add_argument('--quick', action='store_true', help='the ROV only, scaling to 4')
    a = ap.parse_args(argv)
    parts = set(a.only.split(','))
    vessels = ['rov'] if a.quick else list(GRAPHS)
    rtt = None
    if parts & {'baseline', 'graphs'}:
        print('== messaging baseline')
        rtt = rclpy_round_trip()
        print(f'bare rclpy round trip (2 processes, Clock msg): {rtt:.0f} round trips/s'
              if rtt else 'bare rclpy round trip: echo process not discovered')
    if 'models' in parts:
        print('== models, library mode (no ROS)')
        for vessel in vessels:
            _, _, initial, rate = GRAPHS[vessel]
            us, rtf, dt = model_costs(vessel, initial, rate)
            print(f'{vessel}: {us:.1f} us per RK4 step (dt {dt:g} s); with sensors and '
                  f'commands at {rate:g} Hz: real-time factor {rtf:.0f}x')
    if 'graphs' in parts:
        graph_rates(rtt, vessels)
    if 'jitter' in parts:
        realtime_jitter()
    if 'scaling' in parts:
        scaling((1, 4) if a.quick else (1, 4, 10))
    if 'more' in parts:
        rows = extra_benches()
        if rows:
            print('== more')
            for label, value in rows:
                print(f'{label}: {value}')


if __name__ == '__main__':
    main()
