"""Thrust allocator node: `cmd/wrench` (geometry_msgs/WrenchStamped, body FLU) -> `cmd/thrusters`.

    ros2 run vessel_control thrust_allocator --ros-args -r __ns:=/rov -p vessel:=rov

Weighted pseudo-inverse with direction-preserving scaling under saturation
(vessel_control/laws/allocation.py); the thruster geometry and limits come from the vessel's
parameter file, the same numbers the plant uses. Publishes the achieved wrench on
`cmd/wrench_achieved`. It reacts to each wrench at once and stamps its outputs with the wrench's
stamp, so it adds no period of its own to a lockstep loop. Roll and pitch torques are not
controllable by this layout: a non-zero demand is ignored and reported once.
"""
import math

from geometry_msgs.msg import WrenchStamped
from rclpy.node import Node
from vessel_msgs.msg import ThrusterCommand

from vessel_sim.config import load_vessel_config
from vessel_sim.models.base import ParameterError
from vessel_sim.models.thruster_geometry import from_params
from vessel_sim.nodes.common import RELIABLE, Diagnostics, declare_checked, run_node, \
    use_sim_time_override

from ..laws.allocation import ThrustAllocator


def wrench_flu_to_frd(w):
    """[X, Y, Z, N] in FRD from a geometry_msgs/Wrench in FLU."""
    return [w.force.x, -w.force.y, -w.force.z, -w.torque.z]


class ThrustAllocatorNode(Node):
    def __init__(self):
        super().__init__('thrust_allocator', parameter_overrides=use_sim_time_override())
        vessel = declare_checked(self, 'vessel', 'rov', choices=['rov'])
        params_file = declare_checked(self, 'params_file', '')
        weights = declare_checked(self, 'weights', [1.0, 1.0, 1.0, 1.0])
        try:
            cfg = load_vessel_config(vessel, params_file or None)
            T, fmin, fmax = from_params(cfg['model'])
            self.allocator = ThrustAllocator(T, fmin, fmax, weights=list(weights))
        except (KeyError, ValueError, FileNotFoundError) as e:
            if isinstance(e, ParameterError):
                raise
            raise ParameterError('weights' if 'weights' in str(e) else 'params_file',
                                 list(weights) if 'weights' in str(e) else params_file,
                                 str(e))
        self.diag = Diagnostics(self, hardware_id='thrust_allocator')
        self.thrust_pub = self.create_publisher(ThrusterCommand, 'cmd/thrusters', RELIABLE)
        self.achieved_pub = self.create_publisher(WrenchStamped, 'cmd/wrench_achieved', RELIABLE)
        self.create_subscription(WrenchStamped, 'cmd/wrench', self._on_wrench, RELIABLE)

    def _on_wrench(self, msg):
        w = msg.wrench
        values = [w.force.x, w.force.y, w.force.z, w.torque.x, w.torque.y, w.torque.z]
        if not all(math.isfinite(v) for v in values):
            self.diag.report('rejected cmd/wrench', f'non-finite wrench {values}; '
                             'thrusters keep the last command', stamp=msg.header.stamp)
            return
        if w.torque.x != 0.0 or w.torque.y != 0.0:
            self.diag.report('roll/pitch torque ignored', 'the thruster layout controls surge, '
                             'sway, heave and yaw only', stamp=msg.header.stamp)
        result = self.allocator.allocate(wrench_flu_to_frd(w))
        if result.saturated:
            self.diag.report('saturated', f'demand scaled by {result.scale:.3f} to stay within '
                             'the thrust limits', stamp=msg.header.stamp)
        out = ThrusterCommand()
        out.header = msg.header
        out.thrust = [float(f) for f in result.thrust]
        achieved = WrenchStamped()
        achieved.header = msg.header
        X, Y, Z, N = result.achieved
        achieved.wrench.force.x, achieved.wrench.force.y, achieved.wrench.force.z = X, -Y, -Z
        achieved.wrench.torque.z = -N
        self.achieved_pub.publish(achieved)
        self.thrust_pub.publish(out)


def main(args=None):
    run_node(ThrustAllocatorNode, args=args)
