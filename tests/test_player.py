"""The player as a process: /clock and stamps as in the bag, rate factor, generated clock,
filter/remap, pause/resume, bags written by rosbags, damaged bags."""

import numpy as np
import pytest
from rosbags.rosbag2 import StoragePlugin, Writer as RosbagsWriter
from rosbags.typesys import Stores, get_typestore

from test_bag_format import write_run
from vessel_sim.bag.reader import Bag

JAZZY = get_typestore(Stores.ROS2_JAZZY)


def t_of(stamp):
    return stamp.sec * 10**9 + stamp.nanosec


def start_paused(ros_graph, bag, *args, topics=('/clock',)):
    """Start the player paused on `bag`; returns (process, its resume client) once the probe's
    subscriptions to `topics` are matched to it and it offers ~/resume."""
    from std_srvs.srv import Trigger
    proc = ros_graph.start('vessel_sim', 'player', str(bag), '--start-paused',
                           '--wait-for', *topics, *args)
    client = ros_graph.probe().create_client(Trigger, '/player/resume')
    assert ros_graph.spin_until(lambda: (ros_graph.matched(*topics) and
                                         client.service_is_ready()) or proc.poll() is not None,
                                20.0) and proc.poll() is None, ros_graph.output(proc)
    return proc, client


def resume(ros_graph, proc, client, attempts=4):
    """Resume the player (both sides of the topics matched: it waits for its own with
    --wait-for) and wait for its answer, or for its exit at the end of the bag. The request is
    sent again when no answer comes: an answer sent before the player's side of the match to
    our client is complete is lost ('client will not receive response'), and resuming twice
    is resuming once."""
    from std_srvs.srv import Trigger
    for _ in range(attempts):
        future = client.call_async(Trigger.Request())
        ros_graph.spin_until(lambda: future.done() or proc.poll() is not None, 5.0)
        if future.done():
            assert future.result().success, ros_graph.output(proc)
            return
        if proc.poll() is not None:
            return
    raise AssertionError('the player never answered ~/resume: ' + ros_graph.output(proc))


def play(ros_graph, bag, *args, expect, topics=('/clock', '/rov/imu/data'), timeout=30.0,
         best_effort=('/rov/imu/data', '/x/imu')):
    """Play `bag` to its end; returns (process, {topic: [(wall time, message)]}) once the
    process has exited and each topic of `expect` has received its count of messages."""
    from rosgraph_msgs.msg import Clock
    from sensor_msgs.msg import Imu
    from std_msgs.msg import Float64
    types = {'/clock': Clock, '/rov/imu/data': Imu, '/rov/depth_raw': Float64,
             '/x/imu': Imu}
    from rclpy.qos import QoSProfile, ReliabilityPolicy
    # write_run's IMU was recorded as offered best effort (test_bag_format.QOS): so is it played
    be_qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.BEST_EFFORT)
    boxes = {t: ros_graph.collect(types[t], t, be_qos if t in best_effort else 100)
             for t in topics}
    proc, client = start_paused(ros_graph, bag, *args, topics=topics)
    resume(ros_graph, proc, client)
    assert ros_graph.spin_until(lambda: proc.poll() is not None and
                                all(len(boxes[t]) >= n for t, n in expect.items()), timeout), \
        ({t: len(b) for t, b in boxes.items()}, expect, ros_graph.output(proc))
    return proc, boxes


def test_clock_and_stamps_match_the_bag(ros_graph, tmp_path):
    write_run(str(tmp_path / 'bag'), seconds=2.0)
    proc, boxes = play(ros_graph, tmp_path / 'bag', expect={'/clock': 200, '/rov/imu/data': 200})
    assert proc.returncode == 0, ros_graph.output(proc)
    expected = np.arange(200) * 10_000_000
    np.testing.assert_array_equal([t_of(m.clock) for _, m in boxes['/clock']], expected)
    imu = [m for _, m in boxes['/rov/imu/data']]
    np.testing.assert_array_equal([t_of(m.header.stamp) for m in imu], expected)
    np.testing.assert_allclose([m.angular_velocity.x for m in imu], np.arange(200) * 0.01)


@pytest.mark.parametrize('rate', [1.0, 2.0])
def test_rate_factor_scales_bag_time_against_wall_time(ros_graph, tmp_path, rate):
    write_run(str(tmp_path / 'bag'), seconds=3.0)
    proc, boxes = play(ros_graph, tmp_path / 'bag', '--rate', str(rate), expect={'/clock': 300})
    clocks = boxes['/clock']
    assert len(clocks) == 300
    (w0, c0), (w1, c1) = clocks[0], clocks[-1]
    ratio = (t_of(c1.clock) - t_of(c0.clock)) * 1e-9 / (w1 - w0)
    print(f'rate {rate}: /clock advanced {ratio:.3f} s per wall second')
    assert 0.75 * rate < ratio < 1.25 * rate      # loose: a shared machine


def test_generated_clock_filter_and_remap(ros_graph, tmp_path):
    write_run(str(tmp_path / 'bag'), seconds=1.0)
    proc, boxes = play(ros_graph, tmp_path / 'bag', '--topics', '/rov/imu/data',
                       '--remap', '/rov/imu/data:=/x/imu', '--clock-rate', '20',
                       topics=('/clock', '/x/imu'), expect={'/x/imu': 100, '/clock': 20})
    assert proc.returncode == 0, ros_graph.output(proc)
    assert len(boxes['/x/imu']) == 100
    # /clock not played from the bag: generated at 20 Hz on multiples of 50 ms
    np.testing.assert_array_equal([t_of(m.clock) for _, m in boxes['/clock']],
                                  np.arange(0, 1_000_000_000, 50_000_000))


def test_start_offset_and_duration(ros_graph, tmp_path):
    write_run(str(tmp_path / 'bag'), seconds=3.0)
    proc, boxes = play(ros_graph, tmp_path / 'bag', '--start-offset', '1.0', '--duration', '0.5',
                       expect={'/clock': 51})
    stamps = [t_of(m.clock) for _, m in boxes['/clock']]
    assert stamps[0] == 1_000_000_000 and stamps[-1] == 1_500_000_000
    assert len(stamps) == 51


def test_start_paused_then_resume_service(ros_graph, tmp_path):
    write_run(str(tmp_path / 'bag'), seconds=0.5)
    from rosgraph_msgs.msg import Clock
    box = ros_graph.collect(Clock, '/clock', 100)
    proc, client = start_paused(ros_graph, tmp_path / 'bag')
    assert ros_graph.spin_until(lambda: 'paused at 0.000 s' in ros_graph.output(proc), 20), \
        ros_graph.output(proc)                 # it holds the first message
    assert box == []                        # paused: nothing played
    resume(ros_graph, proc, client)
    assert ros_graph.spin_until(lambda: proc.poll() is not None and len(box) >= 50, 20), \
        (len(box), ros_graph.output(proc))
    assert len(box) == 50


def test_plays_a_bag_written_by_rosbags(ros_graph, tmp_path):
    path = tmp_path / 'rosbags_bag'
    Imu = JAZZY.types['sensor_msgs/msg/Imu']
    with RosbagsWriter(path, version=9, storage_plugin=StoragePlugin.MCAP) as writer:
        conn = writer.add_connection('/rov/imu/data', 'sensor_msgs/msg/Imu', typestore=JAZZY)
        for k in range(50):
            msg = Imu(header=JAZZY.types['std_msgs/msg/Header'](
                stamp=JAZZY.types['builtin_interfaces/msg/Time'](sec=5, nanosec=k * 10**7),
                frame_id='imu_link'),
                orientation=JAZZY.types['geometry_msgs/msg/Quaternion'](x=0., y=0., z=0., w=1.),
                orientation_covariance=np.zeros(9),
                angular_velocity=JAZZY.types['geometry_msgs/msg/Vector3'](x=float(k), y=0., z=0.),
                angular_velocity_covariance=np.zeros(9),
                linear_acceleration=JAZZY.types['geometry_msgs/msg/Vector3'](x=0., y=0., z=0.),
                linear_acceleration_covariance=np.zeros(9))
            writer.write(conn, 5 * 10**9 + k * 10**7, JAZZY.serialize_cdr(msg, conn.msgtype))
    # no offered QoS in this bag: the player offers reliable, keep last 10
    proc, boxes = play(ros_graph, path, topics=('/rov/imu/data',), best_effort=(),
                       expect={'/rov/imu/data': 50})
    assert proc.returncode == 0, ros_graph.output(proc)
    assert [m.angular_velocity.x for _, m in boxes['/rov/imu/data']] == [float(k) for k in
                                                                          range(50)]


def test_truncated_bag_names_the_file_and_plays_what_is_readable(ros_graph, tmp_path):
    write_run(str(tmp_path / 'bag'), seconds=3.0, chunk_size=8_000)     # several chunks
    data = (tmp_path / 'bag' / 'bag_0.mcap').read_bytes()
    cut = tmp_path / 'cut.mcap'
    cut.write_bytes(data[:len(data) // 2])
    readable = sum(1 for _ in Bag(str(cut)).messages(['/clock']))
    proc, boxes = play(ros_graph, cut, expect={'/clock': readable})
    assert proc.returncode == 1
    text = ros_graph.output(proc)
    assert 'cut.mcap' in text and 'not a complete MCAP file' in text and 'Traceback' not in text
    stamps = [t_of(m.clock) for _, m in boxes['/clock']]
    assert 50 < len(stamps) < 300
    assert stamps == [k * 10_000_000 for k in range(len(stamps))]


def test_unreadable_bag_is_one_line(ros_graph, tmp_path):
    bad = tmp_path / 'junk.mcap'
    bad.write_bytes(b'not a bag at all')
    proc = ros_graph.start('vessel_sim', 'player', str(bad))
    assert proc.wait(30) == 1
    text = ros_graph.output(proc)
    assert 'junk.mcap' in text and 'bad magic' in text and 'Traceback' not in text


def test_lockstep_topic_unknown_to_the_bag_is_one_line(ros_graph, tmp_path):
    write_run(str(tmp_path / 'bag'), seconds=0.2)
    proc = ros_graph.start('vessel_sim', 'player', str(tmp_path / 'bag'), '--lockstep', '/nope')
    assert proc.wait(30) == 2
    text = ros_graph.output(proc)
    assert '--lockstep /nope' in text and 'Traceback' not in text


def test_loop_starts_again_from_the_beginning(ros_graph, tmp_path):
    from rosgraph_msgs.msg import Clock
    write_run(str(tmp_path / 'bag'), seconds=0.3)
    box = ros_graph.collect(Clock, '/clock', 100)
    proc, client = start_paused(ros_graph, tmp_path / 'bag', '--loop')
    resume(ros_graph, proc, client)
    assert ros_graph.spin_until(lambda: sum(1 for _, m in box if t_of(m.clock) == 0) >= 3, 20)
    ros_graph.stop(proc)
    stamps = [t_of(m.clock) for _, m in box]
    first_lap = stamps[:stamps.index(0, 1)]
    assert first_lap == [k * 10_000_000 for k in range(30)]
