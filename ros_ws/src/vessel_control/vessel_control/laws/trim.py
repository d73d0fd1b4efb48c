"""Automatic trim by model comparison, Drurey (1975) section IV
(docs/submarine.md#automatic-trim). No ROS.

A linear heave/pitch reference model, in trim by construction, is driven by the ACTUAL plane
angles. While the boat needs a steady plane angle to hold depth and pitch, the model accelerates and
the plant does not: e_w = w_model - w_plant and e_q = q_model - q_plant measure the weight and the
fore/aft trim error. During a depth change both accelerate alike and no error appears.

Logic (L2377-2423, L617-630): one fixed-rate on-off pump; dead zones DZ_w, DZ_q; weight first
(auxiliary <-> sea), then trim (forward <-> after). A heavy boat holds depth with positive fairwater
(upward lift), so the in-trim model rises (w_model < 0): e_w < -DZ_w -> HEAVY (auxiliary to sea).
A bow-heavy boat needs a bow-up plane moment, so the model pitches up: e_q > DZ_q -> HEAVY_FORWARD
(forward to after trim). Disengaged in turns (L2399-2413): the 2-DOF model misreads the turn's
squat; while disengaged the model follows the measured w, q and it re-engages `reengage_delay`
after the turn. An ordered weight (kg, heavy +) is a constant downward force in the model's W
equation (L2458-2477), with its own dead zone. `act` False = advise only (passive override,
L2324-2333): the line-up is reported but the pump is not run.

Choices beyond the thesis (documented in params and README): the reference model uses the
corrected U (m' + Z'q) term and, by default, the hydrostatic pitch stiffness driven by the measured
pitch (`hydrostatic`), so that a depth change with its pitch excursion starts no pump. The errors
pass a first-order low-pass filter (`error_filter_tau`) before the dead zones: with measured (noisy)
heave velocity the raw errors chatter across the dead-zone edges; the thesis notes that "filters
would be required to give continuous average plane angles" (L3086-3087). The filtered errors are
the ones reported. A line-up, once ordered, is held for at least `min_run_time` (a valve and pump
cycle; the thesis's shortest run is 20 s): a run goes on even if its error re-enters the dead zone,
and a pump stopped after a run stays stopped that long. With the errors hovering at a dead-zone
edge the line-up would otherwise switch every tick. A turn still stops the pump at once.

The dead zones decide where pumping stops, so the boat ends out of trim by up to their footprint:
on this hull 0.08 ft/s of heave-velocity error is about 17,600 lb of weight, held by 1.8 deg of
fairwater and 0.3 deg of stern planes (docs/submarine.md#automatic-trim).
"""
import math
from dataclasses import dataclass

import numpy as np

from vessel_sim.models.base import ParameterError

from .heave_pitch_model import heave_pitch_model

FT = 0.3048
IN_TRIM, HEAVY, LIGHT, HEAVY_FORWARD, LIGHT_FORWARD, DISENGAGED = range(6)
# TrimStatus mode -> BallastCommand line-up (the numbering is the same by design)
LINEUP_FOR_MODE = {IN_TRIM: 0, HEAVY: 1, LIGHT: 2, HEAVY_FORWARD: 3, LIGHT_FORWARD: 4,
                   DISENGAGED: 0}
MODE_NAMES = {IN_TRIM: 'in trim', HEAVY: 'heavy', LIGHT: 'light', HEAVY_FORWARD: 'heavy forward',
              LIGHT_FORWARD: 'light forward', DISENGAGED: 'disengaged'}


@dataclass
class TrimDecision:
    mode: int
    advised_lineup: int
    lineup: int            # what the pump is ordered to do (0 unless acting)
    heave_velocity_error: float
    pitch_rate_error: float


def _nonneg(name, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
            or value < 0.0:
        raise ParameterError(name, value, '>= 0')
    return float(value)


class TrimController:
    def __init__(self, params, dt=0.1, deadzone_w=0.08 * FT, deadzone_q=0.0008,
                 ordered_weight=0.0, deadzone_w_ordered=0.02 * FT, act=False, hydrostatic=True,
                 zq_term='corrected', turn_rudder=math.radians(2.0),
                 turn_yaw_rate=math.radians(0.2), reengage_delay=20.0, min_speed=0.5,
                 error_filter_tau=5.0, min_run_time=20.0):
        self.params = params
        if isinstance(dt, bool) or not isinstance(dt, (int, float)) or not math.isfinite(dt) \
                or dt <= 0.0:
            raise ParameterError('dt', dt, '> 0 s')
        self.dt = float(dt)         # [s] the control period (reference model, error filter)
        self.deadzone_w = _nonneg('deadzone_w', deadzone_w)
        self.deadzone_q = _nonneg('deadzone_q', deadzone_q)
        self.deadzone_w_ordered = _nonneg('deadzone_w_ordered', deadzone_w_ordered)
        if isinstance(ordered_weight, bool) or not isinstance(ordered_weight, (int, float)) \
                or not math.isfinite(ordered_weight):
            raise ParameterError('ordered_weight', ordered_weight, 'a finite mass [kg]')
        self.ordered_weight = float(ordered_weight)
        self.act = bool(act)
        self.hydrostatic = bool(hydrostatic)
        self.zq_term = zq_term
        self.turn_rudder = _nonneg('turn_rudder', turn_rudder)
        self.turn_yaw_rate = _nonneg('turn_yaw_rate', turn_yaw_rate)
        self.reengage_delay = _nonneg('reengage_delay', reengage_delay)
        self.min_speed = _nonneg('min_speed', min_speed)
        self.error_filter_tau = _nonneg('error_filter_tau', error_filter_tau)
        self.min_run_time = _nonneg('min_run_time', min_run_time)
        self._since = None          # time of the last line-up change (None: free to change)
        self.errors = np.zeros(2)   # filtered (e_w, e_q)
        self.g = float(params.get('gravity', 9.80665))
        heave_pitch_model(params, 1.0, zq_term=zq_term)   # validate the parameters now
        self.state = None           # reference model [w_model, q_model]
        self.mode = IN_TRIM
        self._turn_clear_since = None

    def _derivative(self, model, state, planes, pitch):
        rate = model.A2 @ state + model.B2 @ planes
        if self.hydrostatic:
            rate = rate + model.hydrostatic * pitch
        return rate + model.heave_force_gain * self.ordered_weight * self.g

    def _mode_for(self, e_w, e_q):
        """The thesis's dead-zone logic: weight first, then fore/aft trim."""
        dz_w = self.deadzone_w_ordered if self.ordered_weight != 0.0 else self.deadzone_w
        if e_w < -dz_w:
            return HEAVY
        if e_w > dz_w:
            return LIGHT
        if e_q > self.deadzone_q:
            return HEAVY_FORWARD
        if e_q < -self.deadzone_q:
            return LIGHT_FORWARD
        return IN_TRIM

    def update(self, t, stern, fairwater, w, q, pitch, speed, rudder=0.0, yaw_rate=0.0):
        """The TrimDecision at time t [s], one control period after the last, from the actual
        plane angles and the measured heave velocity, pitch rate, pitch and speed."""
        dt = self.dt
        values = (t, stern, fairwater, w, q, pitch, speed, rudder, yaw_rate)
        if not all(math.isfinite(v) for v in values):
            raise ValueError('non-finite trim controller input')
        if self.state is None:
            self.state = np.array([w, q], dtype=float)
        in_turn = abs(rudder) > self.turn_rudder or abs(yaw_rate) > self.turn_yaw_rate
        if in_turn:
            self._turn_clear_since = None
        elif self._turn_clear_since is None and self.mode == DISENGAGED:
            self._turn_clear_since = t
        disengaged = in_turn or (self.mode == DISENGAGED and
                                 t - self._turn_clear_since < self.reengage_delay)
        if disengaged:
            self.state = np.array([w, q], dtype=float)
            self.errors[:] = 0.0
            self.mode = DISENGAGED
            self._since = None
            return TrimDecision(DISENGAGED, 0, 0, 0.0, 0.0)

        model = heave_pitch_model(self.params, max(speed, self.min_speed), full=False,
                                  zq_term=self.zq_term)
        planes = np.array([stern, fairwater])
        s = self.state                       # classical RK4 of the linear reference model
        k1 = self._derivative(model, s, planes, pitch)
        k2 = self._derivative(model, s + 0.5 * dt * k1, planes, pitch)
        k3 = self._derivative(model, s + 0.5 * dt * k2, planes, pitch)
        k4 = self._derivative(model, s + dt * k3, planes, pitch)
        self.state = s + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)

        raw = self.state - np.array([w, q])
        if self.error_filter_tau > 0.0:
            self.errors += (raw - self.errors) * min(1.0, dt / self.error_filter_tau)
        else:
            self.errors = raw
        e_w, e_q = float(self.errors[0]), float(self.errors[1])
        mode = self._mode_for(e_w, e_q)
        # half a tick of slack: the line-up changes on the tick nearest to min_run_time after
        # the last change
        if mode != self.mode and self._since is not None \
                and t - self._since + 0.5 * dt < self.min_run_time:
            mode = self.mode
        if mode != self.mode:
            self._since = t
        self.mode = mode
        advised = LINEUP_FOR_MODE[mode]
        return TrimDecision(mode, advised, advised if self.act else 0, e_w, e_q)
