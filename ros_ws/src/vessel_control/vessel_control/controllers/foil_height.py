"""Hydrofoil foil height: flies the height, pitch and roll of `setpoint/height_pitch_roll` from
the emulated height sensor and IMU only.

    ros2 run vessel_control foil_height --ros-args -r __ns:=/hydrofoil -p mode:=nagara1974

Inputs: `height` (sensor_msgs/Range, height of the sensor above the local water surface),
`imu/data` (sensor_msgs/Imu: vertical gyro orientation, rate gyros, accelerometers; ENU/FLU,
converted to the marine frame here). Setpoint: vessel_msgs/HeightPitchRollSetpoint taking effect
at its stamp; before the first one the thesis's reference (11.5 ft, level) is flown. Output:
`cmd/foils` (vessel_msgs/FoilFlaps, rad, positive = more lift), from the first tick at which a
valid height and a valid orientation have been heard; an invalid one later holds the last valid.
Law and modes: vessel_control/laws/foil_height.py (nagara1974, platform, forward_only, aft_only);
the platform gains are parameters too (laws/foil_height.py PLATFORM_DEFAULTS), and `height` [m]
is the reference flown before the first setpoint.
"""
import math

from sensor_msgs.msg import Range
from vessel_msgs.msg import FoilFlaps, HeightPitchRollSetpoint

from vessel_sim import frames
from vessel_sim.runtime.law import Law

from ..laws.foil_height import MODES, PLATFORM_DEFAULTS, FoilHeightLaw


def _valid_setpoint(msg):
    values = [msg.height, msg.pitch, msg.roll]
    if not all(math.isfinite(v) for v in values):
        return f'non-finite setpoint {values}'
    if not 0.0 < msg.height < 20.0 or abs(msg.pitch) > 0.35 or abs(msg.roll) > 0.35:
        return f'setpoint {values} outside height (0, 20) m, |pitch|, |roll| <= 0.35 rad'
    return None


class FoilHeight(Law):
    node_name = 'foil_height'
    default_rate = 40.0

    def __init__(self, params, context):
        super().__init__(params, context)
        p = params
        mode = p.choice('mode', list(MODES), 'nagara1974')
        gains = {k: p.number(k, float(v)) for k, v in PLATFORM_DEFAULTS.items()}
        self.default_height = p.number('height', 11.5 * 0.3048, low=0.0, high=20.0,
                                       low_open=True)
        cfg = self.vessel_config('hydrofoil')
        self.law = FoilHeightLaw(mode, dt=1.0 / self.rate, flap_limit=cfg['model']['flap_limit'],
                                 sensor_arm=float(cfg['sensors']['height']['position'][0]),
                                 gravity=cfg['environment']['gravity'], **gains)
        self.height = None
        self.accel = None
        self.setpoints = self.schedule('setpoint/height_pitch_roll', HeightPitchRollSetpoint,
                                       _valid_setpoint)
        self.subscribe('height', Range, self._on_height)
        self.orientation = self.subscribe_imu('imu/data', self._on_imu)
        self.publish('cmd/foils', FoilFlaps)

    def _on_height(self, msg):
        if not math.isfinite(msg.range):    # spray, out of range: keep the last valid height
            return self.reject('height invalid', f'range {msg.range}: last valid height held')
        self.height = msg.range
        self.diag.clear('height invalid')

    def _on_imu(self, msg):
        a = msg.linear_acceleration
        self.accel = frames.flu_to_frd([a.x, a.y, a.z])

    def compute(self, t_ns):
        sp = self.setpoints.current(t_ns)
        ref = (sp.height, sp.pitch, sp.roll) if sp is not None else (self.default_height, 0.0, 0.0)
        roll, pitch, _ = self.orientation.euler
        flaps = self.law.update(t_ns * 1e-9, self.height, roll, pitch, self.accel, ref)
        msg = FoilFlaps()
        msg.forward, msg.aft_mid, msg.aft_port, msg.aft_starboard = (float(f) for f in flaps)
        return [('cmd/foils', msg)]
