"""scripts/bench figure: the recorder's sustained throughput with no drops, beside the raw
writer speed of the same library (mcap) in the same run.

The stream is every topic of the ROV with the IMU at 400 Hz (per sim second: 400 IMU, 400
/clock, 50 each of odom/state/actuators, 10 pressure, range and each of the three command
topics, 5 DVL and altitude, 1 diagnostics: 1041 messages), published by a separate process
with the plant's QoS (reliable, keep last 10) at increasing rate factors. The figure is the
highest rate at which the bag holds every message sent, in messages per second.

Run as a script with --publish RATE SECONDS it is that publisher process.
"""
import os
import signal
import struct
import subprocess
import sys
import tempfile
import time

STREAM = {   # topic: (type, rate [Hz] in sim time)
    '/rov/imu/data': ('sensor_msgs/msg/Imu', 400), '/clock': ('rosgraph_msgs/msg/Clock', 400),
    '/rov/odom': ('nav_msgs/msg/Odometry', 50), '/rov/state': ('vessel_msgs/msg/VesselState', 50),
    '/rov/actuators': ('vessel_msgs/msg/ActuatorState', 50),
    '/rov/pressure': ('sensor_msgs/msg/FluidPressure', 10),
    '/rov/range': ('sensor_msgs/msg/Range', 10),
    '/rov/cmd/thrusters': ('vessel_msgs/msg/ThrusterCommand', 10),
    '/rov/cmd/wrench': ('geometry_msgs/msg/WrenchStamped', 10),
    '/rov/cmd/wrench_achieved': ('geometry_msgs/msg/WrenchStamped', 10),
    '/rov/dvl': ('geometry_msgs/msg/TwistWithCovarianceStamped', 5),
    '/rov/altitude': ('sensor_msgs/msg/Range', 5),
    '/diagnostics': ('diagnostic_msgs/msg/DiagnosticArray', 1),
}
STEP_NS = 2_500_000          # 400 Hz
PER_SIM_SECOND = sum(rate for _, rate in STREAM.values())


def _payloads():
    """Serialized sample of each topic (stamp patched per message: bytes 4..12 of the CDR)."""
    import importlib
    from rclpy.serialization import serialize_message
    out = {}
    for topic, (type_name, _) in STREAM.items():
        pkg, kind, name = type_name.split('/')
        msg = getattr(importlib.import_module(f'{pkg}.{kind}'), name)()
        if hasattr(msg, 'thrust'):
            msg.thrust = [1.0, 2.0, 3.0, 4.0]
        if hasattr(msg, 'thruster_thrust'):
            msg.thruster_names = ['F1', 'F2', 'F3', 'F4']
            msg.thruster_thrust = [1.0] * 4
            msg.thruster_shaft_speed = [1.0] * 4
            msg.thruster_saturated = [False] * 4
        out[topic] = serialize_message(msg)
    return out


def _stamped(data, t_ns):
    return data[:4] + struct.pack('<iI', t_ns // 1_000_000_000, t_ns % 1_000_000_000) + data[12:]


def _schedule(sim_seconds):
    """[(t_ns, topic)] of the stream, in publishing order."""
    steps = int(sim_seconds * 1e9 / STEP_NS)
    out = []
    for k in range(steps):
        t = k * STEP_NS
        for topic, (_, rate) in STREAM.items():
            every = int(round(1e9 / rate / STEP_NS))
            if topic != '/clock' and k % every == 0:
                out.append((t, topic))
        out.append((t, '/clock'))
    return out


def publish(rate, wall_seconds):
    """Publisher process: the stream at `rate` x real time for `wall_seconds`."""
    import importlib
    import rclpy
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    from vessel_sim.nodes.common import ros_init
    ros_init()
    node = rclpy.create_node('bench_publisher')
    qos = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE)
    pubs = {}
    for topic, (type_name, _) in STREAM.items():
        pkg, kind, name = type_name.split('/')
        pubs[topic] = node.create_publisher(getattr(importlib.import_module(f'{pkg}.{kind}'),
                                                    name), topic, qos)
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline and not all(p.get_subscription_count() for p in
                                                  pubs.values()):
        rclpy.spin_once(node, timeout_sec=0.05)
    time.sleep(0.5)
    payloads = _payloads()
    wall0 = time.monotonic()
    sent = 0
    for t_ns, topic in _schedule(rate * wall_seconds):
        delay = wall0 + t_ns * 1e-9 / rate - time.monotonic()
        if delay > 0.001:            # sleep in steps of 1 ms at least (sleep costs ~0.1 ms)
            time.sleep(delay)
        pubs[topic].publish(_stamped(payloads[topic], t_ns))
        sent += 1
    wall = time.monotonic() - wall0
    for p in pubs.values():
        p.wait_for_all_acked()
    print(f'sent {sent} {wall:.3f}', flush=True)
    node.destroy_node()
    rclpy.try_shutdown()


def _recorder_run(rate, wall_seconds, env, tmp):
    from vessel_sim.bag.reader import Bag
    from vessel_sim.tools.ros2run import executable_path
    out = os.path.join(tmp, f'bag_{rate:g}')
    types = [f'{t}={ty}' for t, (ty, _) in STREAM.items()]
    rec = subprocess.Popen([executable_path('vessel_sim', 'recorder'), '--ros-args', '-p',
                            f'output:={out}', '-p', f'types:={types}'], env=env,
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        time.sleep(1.5)
        pub = subprocess.run([sys.executable, __file__, '--publish', str(rate),
                              str(wall_seconds)], env=env, capture_output=True, text=True,
                             timeout=120)
        words = pub.stdout.split()
        sent, wall = int(words[1]), float(words[2])
        time.sleep(0.5)
    finally:
        rec.send_signal(signal.SIGINT)
        rec.wait(30)
    bag = Bag(out)
    got = sum(t.count for t in bag.topics.values())
    return sent, got, wall


def _raw_writer_speed(n=20000, repeats=3):
    """Messages/s of the mcap Writer alone and of our BagWriter on the same payloads (best of
    `repeats`: the machine is shared)."""
    runs = [_raw_writer_once(n) for _ in range(repeats)]
    return max(r[0] for r in runs), max(r[1] for r in runs)


def _raw_writer_once(n):
    from mcap.writer import Writer
    from vessel_sim.bag.writer import BagWriter
    payloads = _payloads()
    sched = _schedule(n / PER_SIM_SECOND)
    data = [(t, topic, _stamped(payloads[topic], t)) for t, topic in sched]
    with tempfile.TemporaryDirectory() as tmp:
        with open(os.path.join(tmp, 'raw.mcap'), 'wb') as f:
            w = Writer(f)
            w.start(profile='ros2')
            sid = w.register_schema('x', 'ros2msg', b'')
            ids = {topic: w.register_channel(topic, 'cdr', sid) for topic in STREAM}
            t0 = time.perf_counter()
            for t, topic, d in data:
                w.add_message(ids[topic], t, d, t)
            w.finish()
            raw = len(data) / (time.perf_counter() - t0)
        bw = BagWriter(os.path.join(tmp, 'bag'))
        for topic, (type_name, _) in STREAM.items():
            bw.add_topic(topic, type_name)
        t0 = time.perf_counter()
        for t, topic, d in data:
            bw.write(topic, t, d)
        bw.close()
        ours = len(data) / (time.perf_counter() - t0)
    return raw, ours


def bench():
    """[(label, value)] rows for scripts/bench."""
    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
    env.setdefault('ROS_DOMAIN_ID', '77')
    best, first_drop = None, None
    with tempfile.TemporaryDirectory() as tmp:
        for rate in (1, 2, 4, 8, 16, 20, 24, 28, 32):
            sent, got, wall = _recorder_run(rate, 3.0, env, tmp)
            print(f'  recorder at {rate:g}x real time ({sent / wall:.0f} msg/s offered): '
                  f'{got}/{sent} recorded', file=sys.stderr)
            if got < sent:
                first_drop = (rate, sent / wall, sent - got)
                break
            best = (rate, sent / wall)
    raw, ours = _raw_writer_speed()
    rows = []
    if best:
        rows.append(('recorder: sustained msgs/s with no drops (ROV topics, IMU 400 Hz, '
                     f'{best[0]:g}x real time)', round(best[1])))
    if first_drop:
        rows.append((f'recorder: first drops at {first_drop[0]:g}x real time (msgs/s '
                     f'offered; {first_drop[2]} lost)', round(first_drop[1])))
    rows.append(('mcap Writer.add_message alone: msgs/s (same payloads)', round(raw)))
    rows.append(('vessel_sim BagWriter.write (chunk policy, sort): msgs/s', round(ours)))
    return rows


if __name__ == '__main__':
    if len(sys.argv) == 4 and sys.argv[1] == '--publish':
        publish(float(sys.argv[2]), float(sys.argv[3]))
    else:
        for label, value in bench():
            print(f'{label}: {value}')
