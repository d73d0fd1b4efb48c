"""Thrust allocator: `cmd/wrench` (geometry_msgs/WrenchStamped, body FLU) -> `cmd/thrusters`.

    ros2 run vessel_control thrust_allocator --ros-args -r __ns:=/rov -p vessel:=rov

Weighted pseudo-inverse with direction-preserving scaling under saturation
(vessel_control/laws/allocation.py); the thruster geometry and limits come from the vessel's
parameter file, the same numbers the plant uses. At each tick it allocates the newest wrench
received since the last one (none: nothing to publish) and publishes the thrusts and the achieved
wrench on `cmd/wrench_achieved`. Roll and pitch torques are not
controllable by this layout: a non-zero demand is ignored and reported.
Parameters: vessel (rov), params_file, weights [4 positive numbers], rate [Hz].
"""
import math

from geometry_msgs.msg import WrenchStamped
from vessel_msgs.msg import ThrusterCommand

from vessel_sim.models.base import ParameterError
from vessel_sim.models.thruster_geometry import from_params
from vessel_sim.runtime.law import Law

from ..laws.allocation import ThrustAllocator as Allocation


def wrench_flu_to_frd(w):
    """[X, Y, Z, N] in FRD from a geometry_msgs/Wrench in FLU."""
    return [w.force.x, -w.force.y, -w.force.z, -w.torque.z]


class ThrustAllocator(Law):
    node_name = 'thrust_allocator'

    def __init__(self, params, context):
        super().__init__(params, context)
        cfg = self.vessel_config('rov')
        weights = params.vector('weights', None, [1.0, 1.0, 1.0, 1.0])
        try:
            self.allocator = Allocation(*from_params(cfg['model']), weights=list(weights))
        except ValueError as e:
            raise ParameterError('weights', list(weights), str(e)) from None
        self.wrench = None
        self.subscribe('cmd/wrench', WrenchStamped, self._on_wrench)
        self.publish('cmd/thrusters', ThrusterCommand)
        self.publish('cmd/wrench_achieved', WrenchStamped)

    def _on_wrench(self, msg):
        w = msg.wrench
        values = [w.force.x, w.force.y, w.force.z, w.torque.x, w.torque.y, w.torque.z]
        if not all(math.isfinite(v) for v in values):
            return self.reject('rejected cmd/wrench', f'non-finite wrench {values}; thrusters '
                               'keep the last command')
        if w.torque.x != 0.0 or w.torque.y != 0.0:
            self.report('roll/pitch torque ignored', 'the thruster layout controls surge, '
                        'sway, heave and yaw only')
        self.wrench = msg

    def compute(self, t_ns):
        if self.wrench is None:
            return []
        msg, self.wrench = self.wrench, None
        result = self.allocator.update(t_ns * 1e-9, wrench_flu_to_frd(msg.wrench))
        if result.saturated:
            self.report('saturated', f'demand scaled by {result.scale:.3f} to stay within the '
                        'thrust limits')
        out = ThrusterCommand()
        out.header.frame_id = self.frame('base_link')
        out.thrust = [float(f) for f in result.thrust]
        achieved = WrenchStamped()
        achieved.header = out.header
        X, Y, Z, N = result.achieved
        achieved.wrench.force.x, achieved.wrench.force.y, achieved.wrench.force.z = X, -Y, -Z
        achieved.wrench.torque.z = -N
        return [('cmd/thrusters', out), ('cmd/wrench_achieved', achieved)]
