"""The plant as a process: topics, types, rates in sim time, bad commands, bad parameters."""
import math
import subprocess

import pytest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import TwistWithCovarianceStamped
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import FluidPressure, Imu, JointState, Range
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage
from vessel_msgs.msg import ActuatorState, ThrusterCommand, VesselState

from graph import PROBE
from vessel_sim import registry
from vessel_sim.tools.ros2run import executable_path

ROV_ENV = '{"current": {"speed": 0.3, "direction": 1.5708}, "seabed_depth": 15.0, ' \
          '"walls": [{"north": 20.0, "east": 0.0, "normal_heading": 3.1416}]}'

TOPICS = {
    '/rov/odom': (Odometry, 50.0), '/rov/state': (VesselState, 50.0),
    '/rov/actuators': (ActuatorState, 50.0), '/rov/imu/data': (Imu, 100.0),
    '/rov/pressure': (FluidPressure, 10.0), '/rov/dvl': (TwistWithCovarianceStamped, 5.0),
    '/rov/altitude': (Range, 5.0), '/rov/range': (Range, 10.0), '/clock': (Clock, 100.0),
}


def stamp(m):
    s = m.clock if isinstance(m, Clock) else m.header.stamp
    return s.sec + s.nanosec * 1e-9


def test_rov_plant_topics_types_and_rates(ros_graph):
    boxes = {t: ros_graph.collect(typ, t, 1000) for t, (typ, _) in TOPICS.items()}
    ros_graph.lockstep('/rov')
    ros_graph.start('vessel_sim', 'plant', ns='/rov', params={
        'vessel': 'rov', 'duration': 10.0, 'initial.down': 5.0, 'environment': f"'{ROV_ENV}'",
        'participants': [PROBE]})
    assert ros_graph.spin_until(lambda: all(stamp(b[-1][1]) >= 9.9 for b in boxes.values() if b)
                                and all(boxes.values()), 60.0), \
        {t: len(b) for t, b in boxes.items()}
    for topic, (typ, rate) in TOPICS.items():
        msgs = [m for _, m in boxes[topic]]
        stamps = sorted({stamp(m) for m in msgs if 1.0 <= stamp(m) < 9.0})
        assert len(stamps) == pytest.approx(8.0 * rate, abs=1), topic   # rate in sim time
        assert all(isinstance(m, typ) for m in msgs)
    # content at t = 0: odom ENU with the vehicle 5 m down; pressure absolute; DVL altitude 10 m
    first = {t: min((m for _, m in b), key=stamp) for t, b in boxes.items()}
    odom = first['/rov/odom']
    assert stamp(odom) == 0.0
    assert odom.header.frame_id == 'odom' and odom.child_frame_id == 'base_link'
    assert odom.pose.pose.position.z == -5.0
    assert first['/rov/pressure'].fluid_pressure == pytest.approx(
        101325.0 + 1025.0 * 9.80665 * 5.0, abs=4 * 5170.0)   # sigma 0.5 % FS / 2
    assert first['/rov/altitude'].range == pytest.approx(10.0 - 0.25, abs=0.3)  # DVL 0.25 m low
    # uncontrolled and 4.9 N buoyant: it rises and drifts east with the current
    last = max((m for _, m in boxes['/rov/odom']), key=stamp)
    assert last.pose.pose.position.z > -5.0
    assert last.pose.pose.position.x > 0.5
    imu = boxes['/rov/imu/data'][-1][1]
    assert imu.linear_acceleration.z == pytest.approx(9.81, abs=0.5)    # specific force, FLU up
    assert imu.angular_velocity_covariance[0] > 0.0
    rng = [m.range for _, m in boxes['/rov/range']]
    assert min(rng) > 15.0 and max(rng) < 25.0      # the wall 20 m ahead


def test_nan_and_out_of_range_commands_rejected_plant_keeps_running(ros_graph):
    """The node's side of bad commands (taken over DDS, reported on /diagnostics, the process
    unharmed); what the plant does with every kind of bad command: test_fuzz_commands.py."""
    diags = ros_graph.collect(DiagnosticArray, '/diagnostics', 100)
    odom = ros_graph.collect(Odometry, '/rov/odom', 1000)
    node = ros_graph.probe()
    pub = node.create_publisher(ThrusterCommand, '/rov/cmd/thrusters', 10)
    plant = ros_graph.start('vessel_sim', 'plant', ns='/rov', params={
        'vessel': 'rov', 'mode': 'realtime', 'rate': 2.0, 'duration': 8.0})
    assert ros_graph.spin_until(lambda: len(odom) > 20 and pub.get_subscription_count() > 0, 30.0)
    # matched on our side: a reliable writer keeps what it sends from now on (3 samples, 10 deep)
    # until the plant has it, however late the plant's side of the match comes
    pub.publish(ThrusterCommand(thrust=[math.nan, 0.0, 0.0, 0.0]))
    pub.publish(ThrusterCommand(thrust=[1.0, 2.0]))
    pub.publish(ThrusterCommand(thrust=[5000.0, 0.0, 0.0, 0.0]))
    n_before = len(odom)

    def reported():
        names = {s.name for _, d in diags for s in d.status}
        return any('rejected cmd/thrusters' in n for n in names) and \
            any('clamped cmd/thrusters' in n for n in names)
    assert ros_graph.spin_until(reported, 20.0), [s.name for _, d in diags for s in d.status]
    assert ros_graph.spin_until(lambda: len(odom) > n_before + 20, 20.0)  # still publishing
    last = odom[-1][1].pose.pose.position
    assert all(math.isfinite(v) for v in (last.x, last.y, last.z))
    counts = {s.name: int(s.values[0].value) for _, d in diags for s in d.status
              if 'rejected cmd/thrusters' in s.name}
    assert max(counts.values()) >= 2     # the NaN and the wrong length
    assert ros_graph.stop(plant) == 0, ros_graph.output(plant)[-1500:]


def test_invalid_parameter_exits_with_one_line(tmp_path):
    """The node's error exit: one line and code 2 (each parameter's own error, without a
    process: test_plant_parameters.py)."""
    from graph import RosGraph
    g = RosGraph(tmp_path)
    out = subprocess.run([executable_path('vessel_sim', 'plant'), '--ros-args',
                          '-p', 'mode:=fast'], env=g.env, capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 2
    lines = [line for line in out.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, out.stderr
    assert "'mode' = 'fast'" in lines[0] and 'allowed' in lines[0]


@pytest.mark.parametrize('vessel', registry.names())
def test_every_vessel_starts_with_nothing_but_its_name(ros_graph, vessel):
    """Defaults that start: the state rate and every other default follow from the model."""
    odom = ros_graph.collect(Odometry, f'/{vessel}/odom', 1000)
    plant = ros_graph.start('vessel_sim', 'plant', ns=f'/{vessel}', params={'vessel': vessel})
    assert ros_graph.spin_until(lambda: len(odom) >= 3 or plant.poll() is not None, 60.0), \
        ros_graph.output(plant)[-2000:]
    assert plant.poll() is None, ros_graph.output(plant)[-2000:]
    assert ros_graph.stop(plant) == 0, ros_graph.output(plant)[-3000:]
    assert odom[0][1].header.frame_id == 'odom'


def test_a_late_subscriber_gets_the_static_frames_and_the_urdf(ros_graph):
    """/tf_static and robot_description are latched (transient local), as stock tf2 and
    robot_state_publisher publish them; publish_tf:=false leaves odom -> base_link to others."""
    from vessel_sim.nodes.common import LATCHED
    joints = ros_graph.collect(JointState, '/submarine/joint_states', 1000)
    tf = ros_graph.collect(TFMessage, '/tf', 1000)
    plant = ros_graph.start('vessel_sim', 'plant', ns='/submarine', params={
        'vessel': 'submarine', 'mode': 'realtime', 'rate': 2.0, 'duration': 30.0,
        'publish_tf': False})
    assert ros_graph.spin_until(lambda: len(joints) >= 5, 60.0), ros_graph.output(plant)[-2000:]
    static = ros_graph.collect(TFMessage, '/tf_static', LATCHED)
    urdf = ros_graph.collect(String, '/submarine/robot_description', LATCHED)
    assert ros_graph.spin_until(lambda: static and urdf, 20.0)
    assert ('base_link', 'imu_link') in {(t.header.frame_id, t.child_frame_id)
                                         for t in static[0][1].transforms}
    assert '<link name="rudder_link">' in urdf[0][1].data
    moving = {(t.header.frame_id, t.child_frame_id) for _, m in tf for t in m.transforms}
    assert moving == {('base_link', f'{s}_link') for s in ('stern_planes', 'fairwater_planes',
                                                           'rudder')}
    assert list(joints[-1][1].name) == ['stern_planes_joint', 'fairwater_planes_joint',
                                        'rudder_joint']
    assert ros_graph.stop(plant) == 0, ros_graph.output(plant)[-3000:]
