"""Test helper process: publishes a plant-like stream (per 10 ms sim step: /clock, a stamped
/rov/pressure, a headerless /rov/depth_raw) as fast as `--period` allows, after every topic has
a subscriber (unless --no-wait), so a test knows exactly what was sent: it goes on from the
first step once its subscribers have acknowledged it, and ends once they have acknowledged the
last. Prints 'done <steps>' when finished, then holds (keeps its publishers) until a signal if
--hold is given.

    python tests/sim_publisher.py --steps 300 [--period 0.002] [--hold]
"""
import argparse
import os
import signal
import sys
import time

import rclpy
from rclpy.duration import Duration
from rclpy.node import Node
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import FluidPressure
from std_msgs.msg import Float64

from vessel_sim.nodes.common import ros_init

DT_NS = 10_000_000
ACK_TIMEOUT = Duration(seconds=20.0)
PROFILE = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'sim_publisher_fastdds.xml')


def acknowledged(pubs, what):
    """Until every matched subscriber holds what was published (exit 1 if one never does)."""
    if not all(pub.wait_for_all_acked(ACK_TIMEOUT) for pub in pubs):
        sys.exit(f'sim_publisher: the subscribers never acknowledged {what}')


def main():
    p = argparse.ArgumentParser()
    p.add_argument('--steps', type=int, default=300)
    p.add_argument('--period', type=float, default=0.002)
    p.add_argument('--hold', action='store_true')
    p.add_argument('--no-wait', action='store_true')
    args = p.parse_args()
    os.environ['FASTRTPS_DEFAULT_PROFILES_FILE'] = PROFILE    # acknowledgements in 50 ms
    ros_init()
    node = Node('sim_publisher')
    pubs = [node.create_publisher(Clock, '/clock', 100),
            node.create_publisher(FluidPressure, '/rov/pressure', 10),
            node.create_publisher(Float64, '/rov/depth_raw', 10)]
    deadline = time.monotonic() + 20.0
    while not args.no_wait and time.monotonic() < deadline and \
            not all(pub.get_subscription_count() > 0 for pub in pubs):
        rclpy.spin_once(node, timeout_sec=0.05)
    for k in range(args.steps):
        t = k * DT_NS
        clock = Clock()
        clock.clock.sec, clock.clock.nanosec = divmod(t, 1_000_000_000)
        pubs[0].publish(clock)
        msg = FluidPressure()
        msg.header.stamp = clock.clock
        msg.fluid_pressure = 101325.0 + k
        pubs[1].publish(msg)
        pubs[2].publish(Float64(data=float(k)))
        if k == 0 and not args.no_wait:
            # matched on our side does not mean on theirs: a reader that has not yet matched
            # us gets the step once it has, from our history, unless later steps pushed it out
            acknowledged(pubs, 'the first step')
        time.sleep(args.period)
    print(f'done {args.steps}', flush=True)
    if args.hold:
        signal.pause()
    acknowledged(pubs, 'the last step')      # before the writers go
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == '__main__':
    sys.exit(main())
