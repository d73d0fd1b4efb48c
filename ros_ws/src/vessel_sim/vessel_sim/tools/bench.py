"""scripts/bench: figures, printed, never asserted.

- the messaging baseline: a bare rclpy publish -> echo in another process -> receive round trip;
- each model's cost per RK4 step (library mode, no ROS) and its library real-time factor;
- the default scenario's lockstep real-time factor, and its step rate as a ratio to the baseline;
- further figures from scripts/bench_models/*.py (each a `bench()` returning rows).
"""
import glob
import importlib.util
import os
import subprocess
import sys
import tempfile
import time

ECHO = r'''
import rclpy, sys
from rosgraph_msgs.msg import Clock
rclpy.init()
n = rclpy.create_node("bench_echo")
pub = n.create_publisher(Clock, "bench/pong", 10)
n.create_subscription(Clock, "bench/ping", lambda m: pub.publish(m), 10)
rclpy.spin(n)
'''


def rclpy_round_trip(n=2000):
    """Round trips per second between this process and an echo process (Clock messages)."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rosgraph_msgs.msg import Clock
    echo = subprocess.Popen([sys.executable, '-c', ECHO])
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


def model_step_cost(vessel, steps=2000, initial=None):
    """Microseconds per RK4 step and the library real-time factor of one vessel."""
    from ..simulation import Simulation
    sim = Simulation.from_config(vessel, seed=1, initial=initial)
    for _ in range(10):
        sim.step()
    t0 = time.perf_counter()
    for _ in range(steps):
        sim.step()
    per_step = (time.perf_counter() - t0) / steps
    return per_step * 1e6, sim.dt / per_step


def scenario_rtf(name, sets=()):
    root = os.environ.get('VESSEL_ROOT', os.getcwd())
    with tempfile.TemporaryDirectory() as out:
        t0 = time.monotonic()
        subprocess.run([os.path.join(root, 'scripts', 'run'), name, '--out', out,
                        *sum((['--set', s] for s in sets), [])], check=True,
                       stdout=subprocess.DEVNULL)
        wall = time.monotonic() - t0
        import json
        with open(os.path.join(out, 'summary.json')) as f:
            summary = json.load(f)
    return summary['duration_s'], summary['wall_time_s'], wall


def extra_benches(root):
    rows = []
    for path in sorted(glob.glob(os.path.join(root, 'scripts', 'bench_models', '*.py'))):
        spec = importlib.util.spec_from_file_location(os.path.basename(path)[:-3], path)
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
        result = mod.bench()
        rows.extend(result if isinstance(result, list) else [result])
    return rows


def main():
    root = os.environ.get('VESSEL_ROOT', os.getcwd())
    print('== messaging baseline')
    rtt = rclpy_round_trip()
    print(f'bare rclpy round trip (2 processes, Clock msg): {rtt:.0f} round trips/s'
          if rtt else 'bare rclpy round trip: echo process not discovered')
    print('== models (library mode, RK4)')
    for vessel, initial in (('rov', {'down': 5.0}),):
        us, rtf = model_step_cost(vessel, initial=initial)
        print(f'{vessel}: {us:.1f} us per RK4 step, library real-time factor {rtf:.0f}x')
    print('== default scenario, lockstep (plant + station keeping + allocator + recorder)')
    sim_s, graph_wall, total_wall = scenario_rtf('rov_station_keeping')
    steps_per_s = sim_s / 0.01 / graph_wall
    print(f'rov_station_keeping: {sim_s:g} s simulated in {graph_wall:.1f} s graph wall time '
          f'({total_wall:.1f} s with setup, metrics and plots): real-time factor '
          f'{sim_s / graph_wall:.1f}x, {steps_per_s:.0f} plant steps/s'
          + (f' = {steps_per_s / rtt:.2f} x the bare round-trip rate' if rtt else ''))
    rows = extra_benches(root)
    if rows:
        print('== more')
        for label, value in rows:
            print(f'{label}: {value}')


if __name__ == '__main__':
    main()
