"""Foil height, pitch and roll control of the PC(H)-1 hydrofoil (flaps). Pure Python, SI, no ROS.

Inputs per step: the height sensor's range to the local water surface (68 ft forward of the CG),
the vertical gyro's roll and pitch and the accelerometers (specific force, body FRD) of the IMU
at the CG. (The rate gyros are not needed: the thesis's law has none, `platform` uses the
accelerometers.) Outputs: the four flap angles [rad], positive = trailing edge down =
more lift on that panel (vessel_msgs/FoilFlaps), limited to +-flap_limit.

Modes
- `nagara1974`: the thesis's law exactly (listing L2123-L2128;
  docs/hydrofoil.md#nagara1974-mode):
  delta_F = K1 (h_ref - h_S), K1 = 5 deg/ft, h_S the sensor height;
  delta_A = K2 (theta_ref - theta), K2 = -98 deg/rad;
  delta_S = K3 (1 + 0.667 s)/(1 + 0.0667 s) (phi_ref - phi), K3 = -82 deg/rad; delta_P = -delta_S.
- `forward_only` (S7, chapter IV.B): delta_F = K1 (h_ref - h_S), the aft flaps held at 0.
- `aft_only` (S8, S9, chapter IV.C): delta_A = -47 deg/ft (h_ref - h_S), the other flaps at 0.
- `platform` (project design [P]): rides a seaway by flying a height estimated from inertial
  data instead of the wave-contaminated sensor height, and damps the motion with the
  accelerometers and rate gyros:
  * complementary height filter (2nd order, crossover `crossover` rad/s): the sensor height
    (corrected for pitch) is trusted below the crossover, the integrated vertical acceleration
    above it. Waves met above the crossover (a head sea meets them at 2-5 rad/s) are not
    followed; longer ones are;
  * the thesis's height and pitch gains on the estimated height, plus integral height action
    (removes the trim offset of the pure proportional law), heave-rate and heave-acceleration
    feedback on both the forward and the aft mid flap (ride control: the flaps cancel the lift
    changes caused by the orbital velocities);
  * the thesis's roll loop, unchanged.
The lead-lag, the filter and the integrator are discretised at the law's period (Tustin for the
lead-lag, forward Euler for the filter with the measured acceleration held over the period).
"""
import math

import numpy as np

from vessel_sim.models.base import ParameterError

FT = 0.3048
DEG = math.pi / 180.0
MODES = ('nagara1974', 'platform', 'forward_only', 'aft_only')

# The thesis's gains in SI (flap rad per m of height error, per rad of attitude error).
K1 = 5.0 * DEG / FT          # 5 deg/ft
K2 = -98.0 * DEG             # -98 deg/rad
K3 = -82.0 * DEG             # -82 deg/rad
K_AFT_ONLY = -47.0 * DEG / FT      # -47 deg/ft, aft-foil-only height loop (chapter IV.C)
LEAD_T1, LEAD_T2 = 0.667, 0.0667   # LEDLAG(0, 0.667, 0.0667): zero -1.5, pole -15 [s]
SENSOR_ARM = 68.0 * FT       # LXH, height sensor forward of the CG

# `platform` mode defaults [P], chosen on the thesis's linear model
# (docs/hydrofoil.md#platform-mode):
PLATFORM_DEFAULTS = {
    'crossover': 0.5,                 # [rad/s] height filter: below the P-W2 encounter band
    'height_integral': 0.4 * K1,      # [rad/(m s)] integral height action
    'heave_rate': 0.5 * K1,           # [rad/(m/s)] on the estimated climb rate
    'heave_acceleration': 0.02,       # [rad/(m/s^2)] vertical acceleration to both flaps
}


class FoilHeightLaw:
    def __init__(self, mode='nagara1974', dt=0.025, flap_limit=5.0 * DEG, sensor_arm=SENSOR_ARM,
                 gravity=9.81456, **gains):
        if mode not in MODES:
            raise ParameterError('mode', mode, ' or '.join(MODES))
        if not (isinstance(dt, (int, float)) and 0.0 < dt <= 1.0):
            raise ParameterError('dt', dt, '(0, 1] s')
        if not (isinstance(flap_limit, (int, float)) and 0.0 < flap_limit <= 30.0 * DEG):
            raise ParameterError('flap_limit', flap_limit, '(0, 0.5236] rad')
        self.mode, self.dt, self.flap_limit = mode, float(dt), float(flap_limit)
        self.sensor_arm, self.gravity = float(sensor_arm), float(gravity)
        self.gains = dict(PLATFORM_DEFAULTS)
        for key, value in gains.items():
            if key not in PLATFORM_DEFAULTS:
                raise ParameterError(key, value, 'one of ' + ', '.join(PLATFORM_DEFAULTS))
            if not isinstance(value, (int, float)) or not math.isfinite(value):
                raise ParameterError(key, value, 'a finite number')
            self.gains[key] = float(value)
        if self.gains['crossover'] <= 0.0:
            raise ParameterError('crossover', self.gains['crossover'], '> 0 rad/s')
        # Tustin lead-lag y = (1 + T1 s)/(1 + T2 s) e
        a = 2.0 / self.dt
        self._lead = ((1.0 + LEAD_T1 * a) / (1.0 + LEAD_T2 * a),
                      (1.0 - LEAD_T1 * a) / (1.0 + LEAD_T2 * a),
                      (1.0 - LEAD_T2 * a) / (1.0 + LEAD_T2 * a))
        self.reset()

    def reset(self, height=None):
        self._lead_in = 0.0       # LEDLAG IC = 0
        self._lead_out = 0.0
        self._integral = 0.0
        self._h = height          # height filter state (CG above calm water), set on 1st sample
        self._climb = 0.0

    def update(self, t, height_sensor, roll, pitch, specific_force, setpoint):
        """One control period (`dt`), at time t [s]. `setpoint` = (height [m], pitch [rad],
        roll [rad]); `specific_force` body FRD [m/s^2] (accelerometers). Returns the four flap
        angles (rad): forward, aft_mid, aft_port, aft_starboard."""
        h_ref, theta_ref, phi_ref = setpoint
        roll_err = phi_ref - roll
        lead = self._lead[0] * roll_err + self._lead[1] * self._lead_in \
            - self._lead[2] * self._lead_out
        self._lead_in, self._lead_out = roll_err, lead
        d_s = K3 * lead
        if self.mode == 'nagara1974':
            d_f = K1 * (h_ref - height_sensor)
            d_a = K2 * (theta_ref - pitch)
        elif self.mode == 'forward_only':
            d_f, d_a, d_s = K1 * (h_ref - height_sensor), 0.0, 0.0
        elif self.mode == 'aft_only':
            d_f, d_a, d_s = 0.0, K_AFT_ONLY * (h_ref - height_sensor), 0.0
        else:
            d_f, d_a = self._platform(height_sensor, roll, pitch, specific_force, h_ref,
                                      theta_ref)
        lim = self.flap_limit
        return np.clip([d_f, d_a, -d_s, d_s], -lim, lim)

    def _platform(self, height_sensor, roll, pitch, f_body, h_ref, theta_ref):
        g = self.gains
        # vertical acceleration, up positive: a_ned = R f + g e_z
        cr, sr, cp, sp = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch)
        f_down = -sp * f_body[0] + cp * sr * f_body[1] + cp * cr * f_body[2]
        accel_up = -(f_down + self.gravity)
        h_meas = height_sensor - self.sensor_arm * sp   # CG above the local surface at the sensor
        if self._h is None:
            self._h = h_meas
        wc = g['crossover']
        err = h_meas - self._h
        self._h += self.dt * (self._climb + 2.0 * wc * err)
        self._climb += self.dt * (accel_up + wc * wc * err)
        h_sensor_est = self._h + self.sensor_arm * sp    # as the thesis's loop, inertially smoothed
        h_err = h_ref - h_sensor_est
        # integrate only while the forward flap is not saturated (anti wind-up)
        d_f = K1 * h_err + g['height_integral'] * self._integral \
            - g['heave_rate'] * self._climb - g['heave_acceleration'] * accel_up
        if abs(d_f) < self.flap_limit:
            self._integral += self.dt * h_err
        d_a = K2 * (theta_ref - pitch) - g['heave_acceleration'] * accel_up
        return d_f, d_a
