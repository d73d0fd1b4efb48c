"""A recorder that falls behind loses nothing in lockstep: the plant waits once it is more than
100 ticks ahead of what the recorder reports having read (docs/lockstep.md#flow-control).

The recorder is stopped (SIGSTOP) for 3 s while the ROV plant runs alone, which left free would
run 30 s of simulated time past the recorder in that time, three times the QoS history of its
100 Hz topics: every sample must still be in the bag."""
import signal

from rosgraph_msgs.msg import Clock

from vessel_sim.bag.reader import Bag

DURATION = 30.0


def test_a_stopped_recorder_holds_the_plant_and_the_bag_is_complete(ros_graph):
    bag = ros_graph.tmp / 'bag'
    clock = ros_graph.collect(Clock, '/clock')
    recorder = ros_graph.start('vessel_sim', 'recorder', params={
        'output': str(bag), 'all': True, 'lockstep': True, 'lockstep_namespaces': ['/rov']})
    plant = ros_graph.start('vessel_sim', 'plant', ns='/rov', params={
        'vessel': 'rov', 'duration': DURATION, 'seed': 2, 'participants': ['/recorder'],
        'lockstep_timeout': 60.0})

    def sim_time():
        return clock[-1][1].clock.sec + clock[-1][1].clock.nanosec * 1e-9 if clock else -1.0

    assert ros_graph.spin_until(lambda: sim_time() >= 0.5, 60.0), ros_graph.output(plant)
    recorder.send_signal(signal.SIGSTOP)
    try:
        # the stimulus: 3 s stopped, unless the plant runs away from it first
        ahead = ros_graph.spin_until(lambda: sim_time() >= 15.0, 3.0)
    finally:
        recorder.send_signal(signal.SIGCONT)
    assert not ahead, f'the plant ran to t = {sim_time():.2f} s past a stopped recorder'
    assert ros_graph.spin_until(lambda: plant.poll() is not None, 120.0), \
        ros_graph.output(plant)[-2000:]
    assert plant.returncode == 0, ros_graph.output(plant)[-2000:]
    assert 'lockstep timeout' not in ros_graph.output(plant)
    assert ros_graph.stop(recorder) == 0, ros_graph.output(recorder)[-2000:]
    counts = {}
    for _, topic, _ in Bag(str(bag)).messages():
        counts[topic] = counts.get(topic, 0) + 1
    ticks = int(DURATION * 100) + 1
    assert counts['/clock'] == ticks and counts['/rov/imu/data'] == ticks
    assert counts['/rov/odom'] == counts['/rov/state'] == int(DURATION * 50) + 1
