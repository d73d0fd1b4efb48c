"""The default scenario end to end: scripts/run, the bag, the closed-loop result, the metrics."""
import json
import math
import os
import subprocess

import numpy as np
import pytest

from graph import ROOT

EXPECTED_TYPES = {
    '/rov/odom': 'nav_msgs/msg/Odometry',
    '/rov/state': 'vessel_msgs/msg/VesselState',
    '/rov/imu/data': 'sensor_msgs/msg/Imu',
    '/rov/pressure': 'sensor_msgs/msg/FluidPressure',
    '/rov/dvl': 'geometry_msgs/msg/TwistWithCovarianceStamped',
    '/rov/altitude': 'sensor_msgs/msg/Range',
    '/rov/range': 'sensor_msgs/msg/Range',
    '/rov/actuators': 'vessel_msgs/msg/ActuatorState',
    '/rov/cmd/wrench': 'geometry_msgs/msg/WrenchStamped',
    '/rov/cmd/thrusters': 'vessel_msgs/msg/ThrusterCommand',
    '/rov/setpoint/pose': 'geometry_msgs/msg/PoseStamped',
    '/clock': 'rosgraph_msgs/msg/Clock',
    '/diagnostics': 'diagnostic_msgs/msg/DiagnosticArray',
}


@pytest.fixture(scope='module')
def run_dir(tmp_path_factory):
    from graph import RosGraph
    out = tmp_path_factory.mktemp('rov_run')
    env = RosGraph(out).env
    proc = subprocess.run([os.path.join(ROOT, 'scripts', 'run'), 'rov_station_keeping',
                           '--set', 'duration=60', '--out', str(out / 'run')], env=env,
                          capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert proc.stdout.strip().splitlines()[-1] == str(out / 'run')
    return out / 'run'


def test_station_keeping_holds_on_emulated_sensors(run_dir):
    m = json.load(open(run_dir / 'summary.json'))['metrics']
    assert m['position_error_max_m'] < 0.5
    assert m['heading_error_max_deg'] < 5.0
    for png in ('track.png', 'errors.png', 'thrusts.png'):
        assert (run_dir / png).stat().st_size > 10_000


def test_bag_opens_with_both_readers_and_carries_standard_types(run_dir):
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore
    from pathlib import Path
    with AnyReader([Path(run_dir / 'bag')],
                   default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        types = {c.topic: c.msgtype for c in reader.connections}
        counts = {c.topic: c.msgcount for c in reader.connections}
    for topic, typ in EXPECTED_TYPES.items():
        assert types.get(topic) == typ, topic
    assert counts['/rov/imu/data'] == pytest.approx(60 * 100 + 1, abs=2)
    assert counts['/rov/cmd/thrusters'] == pytest.approx(60 * 10 + 1, abs=2)

    from mcap.reader import make_reader
    mcap_file = next((run_dir / 'bag').glob('*.mcap'))
    with open(mcap_file, 'rb') as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        assert reader.get_header().profile == 'ros2'
        channels = {c.topic: c for c in summary.channels.values()}
        assert {c.message_encoding for c in channels.values()} == {'cdr'}
        assert summary.schemas[channels['/rov/odom'].schema_id].encoding == 'ros2msg'
        last_imu = None
        for schema, channel, message in reader.iter_messages(topics=['/rov/imu/data']):
            last_imu = message
    assert last_imu.log_time == 60_000_000_000     # log time = simulation time


def test_station_keeping_metrics_on_a_known_track():
    from vessel_sim.metrics.rov import station_keeping
    t = np.arange(0.0, 60.0, 0.02)
    # 0.3 m east offset, 0.4 m too shallow, heading north + 2 deg, after 30 s
    yaw_enu = math.pi / 2 - math.radians(2.0)
    series = {'/rov/odom': {
        't': t, 'pose.pose.position.x': np.full_like(t, 0.3),
        'pose.pose.position.y': np.zeros_like(t), 'pose.pose.position.z': np.full_like(t, -4.6),
        'pose.pose.orientation.x': np.zeros_like(t), 'pose.pose.orientation.y': np.zeros_like(t),
        'pose.pose.orientation.z': np.full_like(t, math.sin(yaw_enu / 2)),
        'pose.pose.orientation.w': np.full_like(t, math.cos(yaw_enu / 2))}}
    scenario = {'vessel': 'rov', 'setpoints': [{'topic': 'setpoint/pose', 'fields': {'pose': {
        'position': {'x': 0.0, 'y': 0.0, 'z': -5.0},
        'orientation': {'z': math.sin(math.pi / 4), 'w': math.cos(math.pi / 4)}}}}]}
    m = station_keeping(series, scenario)
    assert m['position_error_max_m'] == pytest.approx(0.5, abs=1e-4)
    assert m['position_error_rms_m'] == pytest.approx(0.5, abs=1e-4)
    assert m['depth_error_max_m'] == pytest.approx(0.4, abs=1e-4)
    assert m['heading_error_max_deg'] == pytest.approx(2.0, abs=1e-3)
