"""LQR depth and pitch autopilot of Drurey (1975), docs/submarine.md#depth-and-pitch-autopilot.
No ROS.

Two modes, both designed on the heave/pitch model built from the plant's parameters
(`heave_pitch_model`):
- 'drurey1975': the thesis's design. Reduced model (theta column zero: z_dot = w, no hydrostatic
  stiffness), Q = diag(E, 0, D, 0), R = C I, steady-state Riccati gains at the reference speed
  25.33 ft/s (the limit of the thesis's backward-integrated Riccati equation, solved here as the
  algebraic equation), scheduled by speed: K12, K14, K23, K34 x (U_ref/U)^2 and K22, K24, K44
  x (U_ref/U)^3 (L1421-1470), the law delta = -(1/C) (K B(U))^T e with B at the measured speed.
- 'full': the 4-state model with -U theta and the hydrostatic stiffness, Riccati solved at the
  current speed (re-solved when it changes by more than `resolve_fraction`), optional integral
  action on the depth and pitch errors.
Both: error limiter on depth/pitch errors (+-2 ft / +-10 deg, L1544), first-order low-pass filter on
the plane orders (L1532-1535; time constant lost: 1.5 s in drurey1975 mode is a choice, off by
default in full mode), plane position limits.
Weights are in the thesis's units (depth in ft, angles in rad): Q_SI = diag(E/ft^2, 0, D, 0).
"""
import math

import numpy as np
from scipy.linalg import solve_continuous_are

from vessel_sim.models.base import ParameterError

from .heave_pitch_model import heave_pitch_model

FT = 0.3048
REFERENCE_SPEED = 25.33 * FT     # [m/s] the thesis's gain speed (L1438)
MODES = ('drurey1975', 'full')
# thesis exponents of the speed schedule, for K[i][j] (0-based; symmetric)
_SCHEDULE = {(0, 1): 2, (0, 3): 2, (1, 2): 2, (2, 3): 2, (1, 1): 3, (1, 3): 3, (3, 3): 3}


def _positive(name, value, allow_zero=False):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
            or value < 0.0 or (value == 0.0 and not allow_zero):
        raise ParameterError(name, value, '>= 0' if allow_zero else '> 0')
    return float(value)


class DepthPitchLQR:
    def __init__(self, params, mode='drurey1975', C=10.0, D=3000.0, E=1.0, dt=0.1, limiter=True,
                 depth_error_limit=2.0 * FT, pitch_error_limit=math.radians(10.0),
                 filter_tau=None, plane_limit=math.radians(25.0), zq_term=None,
                 integral=True, integral_depth_weight=1.0e-3, integral_pitch_weight=1.0,
                 reference_speed=REFERENCE_SPEED, resolve_fraction=0.01, min_speed=0.5):
        if mode not in MODES:
            raise ParameterError('mode', mode, 'one of ' + ', '.join(MODES))
        self.params = params
        self.mode = mode
        self.dt = _positive('dt', dt)     # [s] the control period (filter, integrals)
        self.C = _positive('C', C)
        self.D = _positive('D', D, allow_zero=True)
        self.E = _positive('E', E, allow_zero=True)
        self.limiter = bool(limiter)
        self.depth_error_limit = _positive('depth_error_limit', depth_error_limit)
        self.pitch_error_limit = _positive('pitch_error_limit', pitch_error_limit)
        # The thesis needed the filter on its reduced design; on the full design a lag the design
        # does not know about destabilises the fast pitch loop, so it is off by default there.
        if filter_tau is None:
            filter_tau = 1.5 if mode == 'drurey1975' else 0.0
        self.filter_tau = _positive('filter_tau', filter_tau, allow_zero=True)
        self.plane_limit = _positive('plane_limit', plane_limit)
        # the thesis's formulas show Z'q alone; the full mode uses the true linearisation
        self.zq_term = zq_term or ('thesis' if mode == 'drurey1975' else 'corrected')
        self.integral = bool(integral) and mode == 'full'
        self.integral_weights = (_positive('integral_depth_weight', integral_depth_weight, True),
                                 _positive('integral_pitch_weight', integral_pitch_weight, True))
        self.reference_speed = _positive('reference_speed', reference_speed)
        self.resolve_fraction = _positive('resolve_fraction', resolve_fraction, True)
        self.min_speed = _positive('min_speed', min_speed)
        self.Q = np.diag([self.E / FT ** 2, 0.0, self.D, 0.0])
        self.R = self.C * np.eye(2)
        self.planes = np.zeros(2)          # filtered orders (ds, db)
        self.integrals = np.zeros(2)       # of the (limited) depth and pitch errors [m s, rad s]
        self._gain_speed = None
        self._gain = None
        if mode == 'drurey1975':
            model = heave_pitch_model(params, self.reference_speed, full=False,
                                      zq_term=self.zq_term)
            self.K_ref = solve_continuous_are(model.A, model.B, self.Q, self.R)

    # ---- gains ------------------------------------------------------------------------------
    def riccati_gain(self, speed):
        """State-feedback gain G (delta = -G e) at a speed; e = [z, w, theta, q (, iz, itheta)]."""
        U = max(float(speed), self.min_speed)
        if self.mode == 'drurey1975':
            ratio = self.reference_speed / U
            K = self.K_ref.copy()
            for (i, j), n in _SCHEDULE.items():
                K[i, j] = K[j, i] = self.K_ref[i, j] * ratio ** n
            B = heave_pitch_model(self.params, U, full=False, zq_term=self.zq_term).B
            return (K @ B).T / self.C        # -(1/C) F^T e with F = K B (thesis 5.4)
        model = heave_pitch_model(self.params, U, full=True, zq_term=self.zq_term)
        A, B, Q = model.A, model.B, self.Q
        if self.integral:
            A = np.block([[A, np.zeros((4, 2))], [np.eye(6)[[0, 2], :4], np.zeros((2, 2))]])
            B = np.vstack([B, np.zeros((2, 2))])
            Q = np.diag(np.concatenate([np.diag(Q), [self.integral_weights[0] / FT ** 2,
                                                      self.integral_weights[1]]]))
        K = solve_continuous_are(A, B, Q, self.R)
        return np.linalg.solve(self.R, B.T @ K)

    def gain(self, speed):
        U = max(float(speed), self.min_speed)
        if self._gain is None or \
                abs(U - self._gain_speed) > self.resolve_fraction * self._gain_speed:
            self._gain, self._gain_speed = self.riccati_gain(U), U
        return self._gain

    # ---- law --------------------------------------------------------------------------------
    def errors(self, depth, pitch, depth_order, pitch_order):
        ez, eth = depth - depth_order, pitch - pitch_order
        if self.limiter:
            ez = float(np.clip(ez, -self.depth_error_limit, self.depth_error_limit))
            eth = float(np.clip(eth, -self.pitch_error_limit, self.pitch_error_limit))
        return ez, eth

    def update(self, t, depth, w, pitch, q, speed, depth_order, pitch_order=0.0):
        """Plane orders (stern, fairwater) [rad] at time t [s], one control period after the
        last, ControlSurfaces sign convention, after the low-pass filter and the position limit.
        `w` is body heave velocity (or depth rate)."""
        dt = self.dt
        values = (t, depth, w, pitch, q, speed, depth_order, pitch_order)
        if not all(math.isfinite(v) for v in values):
            raise ValueError('non-finite autopilot input')
        ez, eth = self.errors(depth, pitch, depth_order, pitch_order)
        e = [ez, w, eth, q]
        G = self.gain(speed)
        if self.integral:
            e += list(self.integrals)
        raw = -G @ np.array(e)
        raw = np.clip(raw, -self.plane_limit, self.plane_limit)
        if self.integral and np.all(np.abs(self.planes) < self.plane_limit):
            self.integrals += dt * np.array([ez, eth])     # no wind-up while saturated
        if self.filter_tau > 0.0:
            self.planes += (raw - self.planes) * min(1.0, dt / self.filter_tau)
        else:
            self.planes = raw
        return float(self.planes[0]), float(self.planes[1])
