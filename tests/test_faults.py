"""Faults of a running graph: a controller killed and restarted, the recorder restarted (every
node a process, the probe watching the topics); injected sensor faults (the plant in this
process)."""
import math
import signal

import pytest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped
from rosgraph_msgs.msg import Clock
from vessel_msgs.msg import ActuatorState, ThrusterCommand

from graph import PROBE
from plant_loop import plant, run
from vessel_sim.bag.reader import Bag

ROV_ENV = '{"current": {"speed": 0.3, "direction": 1.5708}, "seabed_depth": 15.0, ' \
          '"walls": [{"north": 20.0, "east": 0.0, "normal_heading": 3.1416}]}'


def t_of(stamp):
    return stamp.sec + stamp.nanosec * 1e-9


def statuses(diags, needle):
    """(stamp [s], status) of every published status whose name contains needle."""
    return [(t_of(d.header.stamp), s) for _, d in diags for s in d.status if needle in s.name]


def test_controller_killed_and_restarted_safe_action_then_lockstep_resumes(ros_graph):
    diags = ros_graph.collect(DiagnosticArray, '/diagnostics', 1000)
    clock = ros_graph.collect(Clock, '/clock', 1000)
    cmds = ros_graph.collect(ThrusterCommand, '/rov/cmd/thrusters', 1000)
    acts = ros_graph.collect(ActuatorState, '/rov/actuators', 1000)
    msg = PoseStamped()
    msg.header.frame_id = 'odom'
    msg.pose.position.z = -5.0
    msg.pose.orientation.z = msg.pose.orientation.w = math.sqrt(0.5)
    ros_graph.latched(PoseStamped, '/rov/setpoint/pose', msg)
    ros_graph.lockstep('/rov')
    ros_graph.start('vessel_control', 'station_keeping', ns='/rov')
    allocator = ros_graph.start('vessel_control', 'thrust_allocator', ns='/rov')
    plant = ros_graph.start('vessel_sim', 'plant', ns='/rov', params={
        'vessel': 'rov', 'lockstep_timeout': 3.0, 'command_timeout': 1.0, 'initial.down': 5.0,
        'environment': f"'{ROV_ENV}'",
        'participants': ['/rov/station_keeping', '/rov/thrust_allocator', PROBE]})

    def now():
        return t_of(clock[-1][1].clock) if clock else 0.0
    assert ros_graph.spin_until(lambda: now() >= 5.0 and cmds, 60.0), \
        ros_graph.output(plant)[-2000:]
    assert not statuses(diags, 'lockstep timeout'), 'the loop was not closed before the kill'
    ros_graph.stop(allocator, signal.SIGKILL)
    assert ros_graph.spin_until(lambda: statuses(diags, 'stale cmd/thrusters'), 30.0), \
        ros_graph.output(plant)[-2000:]
    last_cmd = max(t_of(m.header.stamp) for _, m in cmds)
    t_stale, stale = statuses(diags, 'stale cmd/thrusters')[0]
    assert stale.level == DiagnosticStatus.WARN
    assert 'thrusters = [0, 0, 0, 0]' in stale.message
    assert t_stale == pytest.approx(last_cmd + 1.0, abs=0.05)      # command_timeout, sim time
    assert statuses(diags, 'lockstep timeout')       # and it went on without the allocator
    # the run goes on without the allocator: sim time advances, thrust decays to zero
    assert ros_graph.spin_until(lambda: now() > t_stale + 5.0, 20.0)
    assert plant.poll() is None
    quiet = [m for _, m in acts if t_stale + 3.0 <= t_of(m.header.stamp) <= t_stale + 5.0]
    assert quiet and all(abs(f) < 0.5 for m in quiet for f in m.thruster_thrust)

    n_cmds = len(cmds)
    ros_graph.start('vessel_control', 'thrust_allocator', ns='/rov')
    assert ros_graph.spin_until(lambda: len(cmds) > n_cmds, 30.0)
    resumed = t_of(cmds[n_cmds][1].header.stamp)

    # The plant admits the new allocator at a tick and waits for it from then on: count from
    # the plant's own report that the commands resumed.
    def cleared_at():
        return next((t for t, s in statuses(diags, 'stale cmd/thrusters')
                     if s.level == DiagnosticStatus.OK and t >= resumed), None)
    assert ros_graph.spin_until(lambda: cleared_at() is not None and
                                now() > cleared_at() + 5.0, 30.0)
    back = cleared_at()
    # lockstep again: a command for every 0.1 s tick (a free-running plant outpaces the loop)
    stamps = sorted({round(t_of(m.header.stamp), 3) for _, m in cmds[n_cmds:]})
    window = [t for t in stamps if back + 1.0 <= t <= back + 4.0]
    timeouts = [(t, s.message) for t, s in statuses(diags, 'lockstep timeout') if t >= back]
    assert len(window) == 31, (resumed, back, window, timeouts)
    late = [m for _, m in acts if t_of(m.header.stamp) > back + 1.0]
    assert any(abs(f) > 1.0 for m in late for f in m.thruster_thrust)   # thrusting again
    assert plant.poll() is None


def test_injected_sensor_faults_reach_the_sensors_and_diagnostics():
    """In this process: the plant as the node runs it (VesselPlant on the tick engine), its
    parameters as the node takes them (fault windows as YAML text)."""
    rov = plant('/rov', vessel='rov', **{
        'initial.down': 5.0, 'initial.u': 0.5, 'environment': ROV_ENV, 'seed': 3,
        'sensors.dvl.faults': '[{kind: freeze, start: 2.0, end: 4.0}]',
        'sensors.pressure.faults': '[{kind: dropout, start: 3.0, end: 5.0}]',
        'sensors.imu.dropout': 0.25})
    run([rov], 8.0)
    out = rov.published
    dvl, pressure, imu = out['dvl'], out['pressure'], out['imu/data']
    diags = out['/diagnostics']
    # freeze: the last sample before 2 s repeated with new stamps, then fresh samples
    frozen = [m.twist.twist.linear for m in dvl if 2.0 <= t_of(m.header.stamp) < 4.0]
    before = [m.twist.twist.linear for m in dvl if t_of(m.header.stamp) < 2.0]
    after = [m.twist.twist.linear for m in dvl if t_of(m.header.stamp) >= 4.0]
    assert len(frozen) == 10 and all(v == before[-1] for v in frozen)
    assert len(after) == 21 and len({(v.x, v.y, v.z) for v in after}) > 10
    # dropout window: no pressure sample stamped in [3, 5)
    p_t = [t_of(m.header.stamp) for m in pressure]
    assert not [t for t in p_t if 3.0 <= t < 5.0] and len(p_t) == 81 - 20
    # random dropouts: about a quarter of the IMU samples lost
    assert 801 * 0.65 < len(imu) < 801 * 0.85
    level = {name: max(s.level for d in diags for s in d.status if f'plant: {name}' in s.name)
             for name in ('dvl fault', 'pressure fault')}
    assert level == {'dvl fault': DiagnosticStatus.WARN, 'pressure fault': DiagnosticStatus.WARN}
    final = diags[-1]
    counts = {s.name.split(': ', 1)[1]: int(s.values[0].value) for s in final.status}
    assert counts['dvl fault'] == 10 and counts['pressure fault'] == 20
    assert counts['imu dropout'] == 801 - len(imu)
    # a fault window ended: the condition is back to OK, its count kept
    assert {s.name.split(': ', 1)[1]: s.level for s in final.status}['dvl fault'] == \
        DiagnosticStatus.OK


def test_recorder_restarted_mid_run_writes_a_second_readable_bag(ros_graph):
    clock = ros_graph.collect(Clock, '/clock', 1000)
    ros_graph.probe()
    first, second = ros_graph.tmp / 'bag1', ros_graph.tmp / 'bag2'
    recording = {'lockstep': True, 'lockstep_namespaces': ['/rov']}
    rec1 = ros_graph.start('vessel_sim', 'recorder', params={'output': str(first), **recording})
    plant = ros_graph.start('vessel_sim', 'plant', ns='/rov', params={
        'vessel': 'rov', 'mode': 'realtime', 'duration': 8.0, 'initial.down': 5.0,
        'participants': ['/recorder']})
    assert ros_graph.spin_until(lambda: clock and t_of(clock[-1][1].clock) >= 2.0, 60.0)
    assert ros_graph.stop(rec1) == 0
    ros_graph.start('vessel_sim', 'recorder', params={'output': str(second), **recording})
    assert ros_graph.spin_until(lambda: plant.poll() is not None, 60.0)
    assert plant.returncode == 0
    ros_graph.close()       # SIGINT: the second recorder finalises its bag
    odom = []
    for path in (first, second):
        bag = Bag(path)
        assert bag.problems == []
        odom.append([t for t, topic, _ in bag.messages(['/rov/odom'])])
    assert odom[0] and odom[1]
    assert max(odom[0]) < min(odom[1])                       # the second one takes over
    assert max(odom[1]) == pytest.approx(8.0e9, abs=1e6)     # to the end of the run
