"""Submarine depth/pitch autopilot (LQR of Drurey 1975), from emulated sensors only.

    ros2 run vessel_control depth_pitch --ros-args -r __ns:=/submarine -p mode:=drurey1975

Setpoint: `setpoint/depth_pitch` (vessel_msgs/DepthPitchSetpoint) from its stamp on; before the
first one it holds the depth of its first tick at zero pitch. A finite setpoint speed is ordered on
`cmd/propulsion` (SPEED mode) at every tick. Output: `cmd/control_surfaces` (stern and fairwater
planes from the law; the rudder from `rudder_orders`, since this node owns the message), from the
first tick at which the IMU, the pressure sensor and the speed log have been heard.
Parameters:
  mode            drurey1975 | full (vessel_control/laws/lqr_depth_pitch.py) | overshoot (the
                  NSRDC vertical overshoot of scenario S1, laws/vertical_overshoot.py)
  C, D, E         LQR weights (thesis units: ft, rad); limiter; filter_tau [s] (< 0: mode
                  default); plane_limit [rad]; integral (full mode); zq_term ('' : mode default)
  rudder_orders   YAML/JSON text [[t, rudder], ...]: the helm's rudder orders [s, rad], ROS sign
  overshoot_plane_angle, overshoot_check_pitch [rad], overshoot_variant (overshoot | zigzag)
  water_density, atmospheric_pressure, depth_filter_bandwidth: see submarine_sensors.py
"""
import math

import yaml
from vessel_msgs.msg import ControlSurfaces, DepthPitchSetpoint, PropulsionCommand

from vessel_sim.models.base import ParameterError
from vessel_sim.runtime.law import Law

from ..laws.lqr_depth_pitch import DepthPitchLQR
from ..laws.vertical_overshoot import VARIANTS, VerticalOvershoot
from .submarine_sensors import SubmarineSensors


def _valid_setpoint(msg):
    if not (math.isfinite(msg.depth) and math.isfinite(msg.pitch)):
        return f'non-finite depth/pitch ({msg.depth}, {msg.pitch})'
    if abs(msg.pitch) > math.radians(30.0):
        return f'pitch {msg.pitch} rad beyond +-30 deg'
    if math.isinf(msg.speed) or (math.isfinite(msg.speed) and msg.speed < 0.0):
        return f'speed {msg.speed} m/s: NaN (keep) or >= 0'
    return None


def parse_rudder_orders(text):
    """[[t, rudder], ...] -> sorted list of (t, rudder); '' -> []."""
    if not text:
        return []
    try:
        items = yaml.safe_load(text)
        orders = sorted((float(t), float(r)) for t, r in items)
    except (yaml.YAMLError, TypeError, ValueError):
        raise ParameterError('rudder_orders', text, 'a list of [t, rudder] pairs') from None
    if not all(math.isfinite(t) and t >= 0.0 and math.isfinite(r) for t, r in orders):
        raise ParameterError('rudder_orders', text, 'finite times >= 0 and angles')
    return orders


class DepthPitch(Law):
    node_name = 'depth_pitch'

    def __init__(self, params, context):
        super().__init__(params, context)
        p = params
        model = self.vessel_config('submarine')['model']
        self.mode = p.choice('mode', ['drurey1975', 'full', 'overshoot'], 'drurey1975')
        C = p.number('C', 10.0, low=0.0, low_open=True)
        D = p.number('D', 3000.0, low=0.0)
        E = p.number('E', 1.0, low=0.0)
        limiter = p.flag('limiter', True)
        filter_tau = p.number('filter_tau', -1.0)
        plane_limit = p.number('plane_limit', math.radians(25.0), low=0.0, high=math.pi / 2,
                               low_open=True)
        integral = p.flag('integral', True)
        zq_term = p.choice('zq_term', ['', 'thesis', 'corrected'], '')
        self.rudder_orders = parse_rudder_orders(p.text('rudder_orders', ''))
        angle = p.number('overshoot_plane_angle', math.radians(20.0))
        check = p.number('overshoot_check_pitch', math.radians(5.0))
        variant = p.choice('overshoot_variant', list(VARIANTS), 'overshoot')
        if self.mode == 'overshoot':
            self.law = VerticalOvershoot(angle, check, variant)
        else:
            self.law = DepthPitchLQR(model, self.mode, C, D, E, dt=1.0 / self.rate,
                                     limiter=limiter,
                                     filter_tau=None if filter_tau < 0 else filter_tau,
                                     plane_limit=plane_limit, zq_term=zq_term or None,
                                     integral=integral)
        self.sensors = SubmarineSensors(self)
        self.setpoints = self.schedule('setpoint/depth_pitch', DepthPitchSetpoint, _valid_setpoint)
        self.publish('cmd/control_surfaces', ControlSurfaces)
        self.publish('cmd/propulsion', PropulsionCommand)
        self.hold_depth = None
        self.planes = (0.0, 0.0)        # held when the autopilot's input is invalid

    def rudder(self, t):
        order = 0.0
        for t_i, r in self.rudder_orders:
            if t_i <= t + 1e-9:
                order = r
        return order

    def compute(self, t_ns):
        t = t_ns * 1e-9
        sp = self.setpoints.current(t_ns)
        s = self.sensors
        if self.hold_depth is None:
            self.hold_depth = s.depth
        depth_order = sp.depth if sp is not None else self.hold_depth
        pitch_order = sp.pitch if sp is not None else 0.0
        roll, pitch, _ = s.euler
        try:
            if self.mode == 'overshoot':
                self.planes = (self.law.update(t, pitch), 0.0)
            else:
                self.planes = self.law.update(t, s.depth, s.heave_velocity(), pitch,
                                              float(s.rates[1]), s.surge, depth_order,
                                              pitch_order)
        except ValueError as e:
            self.report('autopilot input', f'{e}; plane orders held')
        cs = ControlSurfaces()
        cs.stern_planes, cs.fairwater_planes = self.planes
        cs.rudder = self.rudder(t)
        out = [('cmd/control_surfaces', cs)]
        if sp is not None and math.isfinite(sp.speed):
            out.append(('cmd/propulsion', PropulsionCommand(mode=PropulsionCommand.SPEED,
                                                            speed=sp.speed)))
        return out
