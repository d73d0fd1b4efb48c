"""Submarine automatic trim (model comparison of Drurey 1975), from emulated sensors only.

    ros2 run vessel_control trim --ros-args -r __ns:=/submarine -p act:=true

Inputs: `pressure`, `imu/data`, `dvl` (speed log) as for the autopilot, `actuators` for the actual
plane and rudder angles (plane-angle indicators). Outputs at every tick: `trim/status`
(vessel_msgs/TrimStatus: mode, errors, advised line-up, ordered weight) and, only with the
operator's consent (`act`), `cmd/ballast` (vessel_msgs/BallastCommand: the line-up, PUMP_OFF in
trim). Advising, it leaves the pump to the operator (the thesis's passive override), so manual
pump orders on cmd/ballast are not overridden. Nothing is published before the IMU, the pressure
sensor, the speed log and the plane angles have been heard.
Parameters: act (operator consent; false = advise only), deadzone_w [m/s], deadzone_q [rad/s],
ordered_weight [kg, heavy +], deadzone_w_ordered [m/s], hydrostatic, zq_term, turn_rudder [rad],
turn_yaw_rate [rad/s], reengage_delay [s], error_filter_tau [s], min_run_time [s],
pump_rate_fraction; sensor parameters as depth_pitch.
"""
import math

from vessel_msgs.msg import ActuatorState, BallastCommand, TrimStatus

from vessel_sim.runtime.law import REJECTED, Law

from ..laws.trim import LINEUP_FOR_MODE, MODE_NAMES, TrimController
from .submarine_sensors import SubmarineSensors

FT = 0.3048


class Trim(Law):
    node_name = 'trim'

    def __init__(self, params, context):
        super().__init__(params, context)
        p = params
        model = self.vessel_config('submarine')['model']
        self.pump_rate = p.number('pump_rate_fraction', 1.0, low=0.0, high=1.0, low_open=True)
        self.law = TrimController(
            model, dt=1.0 / self.rate,
            deadzone_w=p.number('deadzone_w', 0.08 * FT, low=0.0),
            deadzone_q=p.number('deadzone_q', 0.0008, low=0.0),
            ordered_weight=p.number('ordered_weight', 0.0),
            deadzone_w_ordered=p.number('deadzone_w_ordered', 0.02 * FT, low=0.0),
            act=p.flag('act', False),
            hydrostatic=p.flag('hydrostatic', True),
            zq_term=p.choice('zq_term', ['corrected', 'thesis'], 'corrected'),
            turn_rudder=p.number('turn_rudder', math.radians(2.0), low=0.0),
            turn_yaw_rate=p.number('turn_yaw_rate', math.radians(0.2), low=0.0),
            reengage_delay=p.number('reengage_delay', 20.0, low=0.0),
            error_filter_tau=p.number('error_filter_tau', 5.0, low=0.0),
            min_run_time=p.number('min_run_time', 20.0, low=0.0))
        self.sensors = SubmarineSensors(self)
        self.surfaces = None
        self.subscribe('actuators', ActuatorState, self._on_actuators)
        if self.law.act:
            self.publish('cmd/ballast', BallastCommand)
        self.publish('trim/status', TrimStatus)
        self._logged_mode = None

    def _on_actuators(self, msg):
        s = msg.surfaces
        if not all(math.isfinite(v) for v in (s.stern_planes, s.fairwater_planes, s.rudder)):
            return REJECTED
        self.surfaces = (s.stern_planes, s.fairwater_planes, s.rudder)

    def compute(self, t_ns):
        t = t_ns * 1e-9
        s = self.sensors
        decision = None
        stern, fairwater, rudder = self.surfaces
        try:
            decision = self.law.update(t, stern, fairwater, s.heave_velocity(),
                                       float(s.rates[1]), s.euler[1], s.surge, rudder,
                                       float(s.rates[2]))
        except ValueError as e:
            self.report('trim input', f'{e}; pump off')
        cmd = BallastCommand(lineup=decision.lineup if decision else 0,
                             rate_fraction=self.pump_rate)
        status = TrimStatus(acting=self.law.act)
        status.ordered_weight = self.law.ordered_weight
        if decision is not None:
            status.mode = decision.mode
            status.pump_lineup = decision.advised_lineup
            status.heave_velocity_error = decision.heave_velocity_error
            status.pitch_rate_error = decision.pitch_rate_error
            if decision.mode != self._logged_mode:
                self._logged_mode = decision.mode
                self.log(f't = {t:.1f} s: {MODE_NAMES[decision.mode]}'
                         + (f', line-up {LINEUP_FOR_MODE[decision.mode]}'
                            + ('' if self.law.act else ' (advised)')
                            if decision.advised_lineup else ''))
        out = [('trim/status', status)]
        if self.law.act:
            out.insert(0, ('cmd/ballast', cmd))
        return out
