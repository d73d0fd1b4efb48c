"""Manoeuvre driver: executes a standard ship manoeuvre as a lockstep law.

    ros2 run vessel_sim manoeuvre --ros-args -r __ns:=/ship -p manoeuvre:=zigzag \
        -p rudder_angle:=20.0 -p check_angle:=20.0 -p first_side:=starboard

Parameters: manoeuvre (turning | zigzag | spiral | reverse_spiral | crash_stop), rudder_angle,
check_angle [deg], side (turning) / first_side (zig-zag): port | starboard, execute_time [s],
rudder_steps [deg, ROS sign] (spiral), rate_steps [deg/s] (reverse spiral), hold [s] per step
(the longest hold when settling), settle_rate [deg/s^2 of yaw rate (spiral), deg/s of rudder
(reverse spiral); 0 = fixed hold] and settle_window [s] (manoeuvres.StepSequence), rate [Hz].
Inputs: `state` (vessel_msgs/VesselState, the trial's measured track: ground truth) and
`actuators` (the engine order in use, held through the manoeuvre except for the crash stop).
Outputs: `cmd/control_surfaces` (rudder) and `cmd/propulsion` (ENGINE_ORDER), from the first
tick at which both inputs have been heard. Logic: vessel_sim/manoeuvres.py; measures:
vessel_sim/metrics/ship.py.
"""
from vessel_msgs.msg import ActuatorState, ControlSurfaces, PropulsionCommand, VesselState

from ..manoeuvres import Observation, make_manoeuvre
from .law import Law

KINDS = ('turning', 'zigzag', 'spiral', 'reverse_spiral', 'crash_stop')
SPIRAL_STEPS = [25.0, 15.0, 10.0, 5.0, 2.0, 0.0, -2.0, -5.0, -10.0, -15.0, -25.0,
                -15.0, -10.0, -5.0, -2.0, 0.0, 2.0, 5.0, 10.0, 15.0, 25.0]
RATE_STEPS = [0.6, 0.4, 0.2, 0.1, 0.0, -0.1, -0.2, -0.4, -0.6]


class ManoeuvreDriver(Law):
    node_name = 'manoeuvre'

    def __init__(self, params, context):
        super().__init__(params, context)
        p = params
        kind = p.choice('manoeuvre', list(KINDS), 'turning')
        angle = p.number('rudder_angle', 35.0, low=0.0, high=35.0)
        check = p.number('check_angle', angle if angle > 0 else 20.0, low=0.1, high=90.0)
        side = p.choice('side', ['port', 'starboard'], 'port')
        first = p.choice('first_side', ['port', 'starboard'], 'starboard')
        execute = p.number('execute_time', 0.0, low=0.0)
        hold = p.number('hold', 600.0, low=0.0, low_open=True)
        settle = dict(settle_rate=p.number('settle_rate', 0.0, low=0.0),
                      settle_window=p.number('settle_window', 0.0, low=0.0))
        rudder_steps = list(p.vector('rudder_steps', None, SPIRAL_STEPS))
        rate_steps = list(p.vector('rate_steps', None, RATE_STEPS))
        args = {'turning': dict(rudder_deg=angle, side=side),
                'zigzag': dict(rudder_deg=angle, check_deg=check, first_side=first),
                'spiral': dict(rudder_steps_deg=rudder_steps, hold=hold, **settle),
                'reverse_spiral': dict(rate_steps_deg=rate_steps, hold=hold, **settle),
                'crash_stop': {}}[kind]
        self.manoeuvre = make_manoeuvre(kind, execute_time=execute, **args)
        self.state = self.engine = None
        self.subscribe('state', VesselState, self._on_state)
        self.subscribe('actuators', ActuatorState, self._on_actuators)
        self.publish('cmd/control_surfaces', ControlSurfaces)
        self.publish('cmd/propulsion', PropulsionCommand)

    def _on_state(self, msg):
        self.state = msg

    def _on_actuators(self, msg):
        self.engine = msg.engine_order

    def compute(self, t_ns):
        s = self.state
        rudder, engine = self.manoeuvre.update(
            t_ns * 1e-9, Observation(s.heading, s.yaw_rate, s.surge, self.engine))
        return [('cmd/control_surfaces', ControlSurfaces(rudder=float(rudder))),
                ('cmd/propulsion', PropulsionCommand(mode=PropulsionCommand.ENGINE_ORDER,
                                                     engine_order=float(engine)))]
