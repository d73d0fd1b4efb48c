"""Thrust allocator: `cmd/wrench` (geometry_msgs/WrenchStamped, body FLU) -> `cmd/thrusters`.

    ros2 run vessel_control thrust_allocator --ros-args -r __ns:=/rov -p vessel:=rov

Weighted pseudo-inverse with direction-preserving scaling under saturation
(vessel_control/laws/allocation.py) for any thruster set: the thrusters, their geometry and
limits come from the vessel's parameter file (`model.thrusters`, vessel_sim/models/thrusters.py),
the same numbers the plant uses. At each tick it allocates the newest wrench received since the
last one (none: nothing to publish) on the components the set can push, and publishes the thrusts
and the achieved wrench on `cmd/wrench_achieved`. A non-zero demand of a
component the set cannot push (for the ROV roll and pitch torque) is ignored and reported.
Parameters: vessel (one whose params file has a thruster set; rov), params_file, weights [one
positive number per thruster, default 1 each], rate [Hz].
"""
import math

from geometry_msgs.msg import WrenchStamped
from vessel_msgs.msg import ThrusterCommand

from vessel_sim.models.base import ParameterError
from vessel_sim.models.thrusters import AXIS_NAMES, ThrusterSet, axis_names
from vessel_sim.runtime.law import Law

from ..laws.allocation import ThrustAllocator as Allocation


# [X, Y, Z, K, M, N] (FRD) as geometry_msgs/Wrench (FLU) fields: (part, axis, sign)
_FLU = (('force', 'x', 1.0), ('force', 'y', -1.0), ('force', 'z', -1.0),
        ('torque', 'x', 1.0), ('torque', 'y', -1.0), ('torque', 'z', -1.0))


def wrench_flu_to_frd(w):
    """[X, Y, Z, K, M, N] in FRD from a geometry_msgs/Wrench in FLU."""
    return [sign * getattr(getattr(w, part), axis) for part, axis, sign in _FLU]


def thruster_set(vessel, cfg):
    """The thruster set of the vessel's loaded parameter file."""
    entries = (cfg.get('model') or {}).get('thrusters')
    if entries is None:
        raise ParameterError('vessel', vessel, 'a vessel whose parameter file has a thruster set '
                             '(model.thrusters)')
    return ThrusterSet(entries, 'model.thrusters')


class ThrustAllocator(Law):
    node_name = 'thrust_allocator'

    def __init__(self, params, context):
        super().__init__(params, context)
        cfg = self.vessel_config('rov')
        self.thrusters = ts = thruster_set(self.vessel, cfg)
        weights = params.vector('weights', None, [1.0] * len(ts))
        try:
            self.allocator = Allocation(ts.configuration, ts.thrust_min, ts.thrust_max,
                                        weights=list(weights))
        except ValueError as e:     # the weights, or a set whose rows are not independent
            if str(e).startswith('weights'):
                raise ParameterError('weights', list(weights), str(e)) from None
            raise ParameterError('model.thrusters', list(ts.names), str(e)) from None
        # the wrench components the set cannot push: 'roll/pitch torque ignored' for the ROV
        self.ignored = [i for i in range(6) if i not in ts.rows]
        groups = (('force', [i for i in self.ignored if i < 3]),
                  ('torque', [i for i in self.ignored if i >= 3]))
        self.ignored_condition = ' and '.join('/'.join(AXIS_NAMES[i] for i in rows) + ' ' + what
                                              for what, rows in groups if rows) + ' ignored'
        self.ignored_reason = f'the thruster layout controls {axis_names(ts.rows)} only'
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
        if any(values[i] != 0.0 for i in self.ignored):
            self.report(self.ignored_condition, self.ignored_reason)
        self.wrench = msg

    def compute(self, t_ns):
        if self.wrench is None:
            return []
        msg, self.wrench = self.wrench, None
        demand = wrench_flu_to_frd(msg.wrench)
        result = self.allocator.update(t_ns * 1e-9, [demand[i] for i in self.thrusters.rows])
        if result.saturated:
            self.report('saturated', f'demand scaled by {result.scale:.3f} to stay within the '
                        'thrust limits')
        out = ThrusterCommand()
        out.header.frame_id = self.frame('base_link')
        out.thrust = [float(f) for f in result.thrust]
        achieved = WrenchStamped()
        achieved.header = out.header
        for row, value in zip(self.thrusters.rows, result.achieved):
            part, axis, sign = _FLU[row]
            setattr(getattr(achieved.wrench, part), axis, sign * value)
        return [('cmd/thrusters', out), ('cmd/wrench_achieved', achieved)]
