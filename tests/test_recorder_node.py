"""The recorder node as a process: what it writes (read back with rosbags / the salvage walker),
how it stops (SIGINT, SIGTERM, SIGKILL) and how it fails (bad directory, full disk, bad
parameter)."""
import os
import signal
import subprocess
import sys

import numpy as np
import pytest
from rosbags.rosbag2 import Reader
from rosbags.typesys import Stores, get_typestore

from vessel_sim.bag.reader import Bag
from vessel_sim.bag.series import read_series
from waits import on_disk, wait_until

HERE = os.path.dirname(os.path.abspath(__file__))
JAZZY = get_typestore(Stores.ROS2_JAZZY)
TYPES = ["/clock=rosgraph_msgs/msg/Clock", "/rov/pressure=sensor_msgs/msg/FluidPressure",
         "/rov/depth_raw=std_msgs/msg/Float64"]


def start_publisher(ros_graph, *args):
    log = open(ros_graph.tmp / f'publisher-{len(ros_graph.procs)}.log', 'w+')
    proc = subprocess.Popen([sys.executable, os.path.join(HERE, 'sim_publisher.py'), *args],
                            env=ros_graph.env, stdout=log, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL)
    ros_graph.procs.append((proc, log))
    return proc


def start_recorder(ros_graph, out, **params):
    return ros_graph.start('vessel_sim', 'recorder',
                           params={'output': str(out), 'types': str(TYPES), **params})


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_stop_signal_finalises_a_complete_bag(ros_graph, tmp_path, sig):
    out = tmp_path / 'bag'
    rec = start_recorder(ros_graph, out)
    pub = start_publisher(ros_graph, '--steps', '300')
    assert pub.wait(60) == 0, ros_graph.output(pub)
    assert ros_graph.stop(rec, sig) == 0, ros_graph.output(rec)
    assert 'Traceback' not in ros_graph.output(rec)
    with Reader(out) as reader:          # needs metadata.yaml and a complete MCAP summary
        counts = {c.topic: c.msgcount for c in reader.connections}
        assert counts == {'/clock': 300, '/rov/pressure': 300, '/rov/depth_raw': 300}
        for conn, t, raw in reader.messages():
            msg = JAZZY.deserialize_cdr(raw, conn.msgtype)
            if conn.topic == '/rov/pressure':
                # log time = header stamp, payload untouched
                assert t == msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
                assert msg.fluid_pressure == 101325.0 + t // 10_000_000
            elif conn.topic == '/clock':
                assert t == msg.clock.sec * 10**9 + msg.clock.nanosec
            else:
                # headerless: the latest /clock received, close to the step it belongs to
                assert abs(t - msg.data * 10_000_000) <= 100_000_000
    series = read_series(out)
    np.testing.assert_allclose(series['/rov/pressure']['t'], np.arange(300) * 0.01, atol=1e-12)


def test_sigkill_loses_nothing_older_than_the_wall_clock_flush(ros_graph, tmp_path):
    out = tmp_path / 'bag'
    rec = start_recorder(ros_graph, out)
    pub = start_publisher(ros_graph, '--steps', '400', '--hold')
    topics = ('/clock', '/rov/pressure')
    assert wait_until(lambda: 'done 400' in ros_graph.output(pub), 60), ros_graph.output(pub)

    def flushed():          # the idle recorder's wall-clock flush has put every step on disk
        held = on_disk(out, topics)
        return all(len(held.get(t, ())) == 400 for t in topics)
    assert wait_until(flushed, 20), ({t: len(s) for t, s in on_disk(out, topics).items()},
                                     ros_graph.output(rec))
    rec.send_signal(signal.SIGKILL)
    rec.wait(10)
    assert not (out / 'metadata.yaml').exists()
    bag = Bag(str(out))
    assert bag.problems and 'bag_0.mcap' in bag.problems[0]
    series = read_series(bag)
    for topic in topics:
        # everything sent, gap-free: an idle recorder has flushed its open chunk
        np.testing.assert_allclose(series[topic]['t'], np.arange(400) * 0.01, atol=1e-12)


def test_topics_appearing_later_and_regex_selection(ros_graph, tmp_path):
    out = tmp_path / 'bag'
    rec = ros_graph.start('vessel_sim', 'recorder',
                          params={'output': str(out), 'regex': '^/rov/pressure$',
                                  'discovery_period': 0.2})
    assert wait_until(lambda: 'recording to' in ros_graph.output(rec), 60), \
        ros_graph.output(rec)       # up, and looking for topics, before they appear
    pub = start_publisher(ros_graph, '--steps', '600', '--no-wait', '--period', '0.005')
    assert pub.wait(60) == 0
    assert ros_graph.stop(rec) == 0, ros_graph.output(rec)
    with Reader(out) as reader:
        topics = {c.topic: c.msgcount for c in reader.connections}
    assert set(topics) == {'/rov/pressure'}
    assert 100 < topics['/rov/pressure'] <= 600    # found by polling, after discovery


def test_unwritable_output_is_one_line_and_nonzero(ros_graph, tmp_path):
    blocker = tmp_path / 'a_file'
    blocker.write_text('x')
    rec = ros_graph.start('vessel_sim', 'recorder', params={'output': str(blocker / 'bag')})
    assert rec.wait(30) == 1
    text = ros_graph.output(rec)
    assert 'Traceback' not in text
    lines = [line for line in text.splitlines() if 'recorder:' in line]
    assert len(lines) == 1 and 'a_file/bag' in lines[0], text


def test_full_disk_is_one_line_and_nonzero(ros_graph, tmp_path):
    out = tmp_path / 'full'
    rec = start_recorder(ros_graph, out, max_bag_duration=1.0)
    assert wait_until(lambda: (out / 'full_0.mcap').exists(), 20), ros_graph.output(rec)
    os.symlink('/dev/full', out / 'full_1.mcap')     # the second file of the split: no space
    start_publisher(ros_graph, '--steps', '300')
    assert rec.wait(60) == 1
    text = ros_graph.output(rec)
    assert 'Traceback' not in text
    errors = [line for line in text.splitlines() if line.startswith('recorder:')]
    assert len(errors) == 1 and 'No space left on device' in errors[0], text


def test_invalid_parameter_exits_2_naming_it(ros_graph, tmp_path):
    rec = ros_graph.start('vessel_sim', 'recorder',
                          params={'output': str(tmp_path / 'b'), 'flush_period': -1.0})
    assert rec.wait(30) == 2
    assert 'flush_period' in ros_graph.output(rec)


def test_two_recordings_of_the_same_stream_hold_identical_payloads(ros_graph, tmp_path):
    """No wall clock or host name enters what the recorder writes: same stream, same payloads
    per topic, and the same log times for stamped types. (A headerless message is logged at
    the latest /clock received, which depends on the interleaving across topics.)"""
    contents = []
    for run in ('a', 'b'):
        out = tmp_path / run
        rec = start_recorder(ros_graph, out)
        pub = start_publisher(ros_graph, '--steps', '200')
        assert pub.wait(60) == 0
        assert ros_graph.stop(rec) == 0
        with Reader(out) as reader:
            per_topic = {}
            for conn, t, raw in reader.messages():     # log-time order, stable per topic
                per_topic.setdefault(conn.topic, []).append((t, bytes(raw)))
        contents.append(per_topic)
    a, b = contents
    assert set(a) == set(b) == {'/clock', '/rov/pressure', '/rov/depth_raw'}
    for topic in a:
        assert [m[1] for m in a[topic]] == [m[1] for m in b[topic]], topic
    for topic in ('/clock', '/rov/pressure'):
        assert [m[0] for m in a[topic]] == [m[0] for m in b[topic]], topic
    assert len(a['/rov/pressure']) == 200
