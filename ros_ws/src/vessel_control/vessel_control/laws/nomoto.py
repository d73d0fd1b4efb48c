"""First-order Nomoto model T r' + r = K (delta + delta_0): identification from a manoeuvre time
history and autopilot gain design (pole placement, Fossen 2011 section 15.2). No ROS imports.

Signs: delta is the actual rudder angle in the ROS convention (positive turns the bow to
starboard), so K > 0; r positive to starboard. Nomoto constants scale with speed as K = K' U/L,
T = T' L/U (docs/ship.md#nomoto-identification), so one (K', T') pair covers the speed range.
"""
from dataclasses import dataclass

import numpy as np


@dataclass
class Nomoto:
    K: float        # [1/s]
    T: float        # [s]
    bias: float = 0.0   # rudder offset delta_0 [rad] (asymmetry)

    def nondimensional(self, speed, length):
        return self.K * length / speed, self.T * speed / length

    @classmethod
    def from_nondimensional(cls, k_prime, t_prime, speed, length):
        speed = max(speed, 0.1)
        return cls(k_prime * speed / length, t_prime * length / speed)


def identify(t, r, delta):
    """Least-squares fit of the integrated Nomoto equation
    r(t) - r(0) = (1/T) integral(K (delta + delta_0) - r) dt  (robust to noise, no derivatives).
    Returns Nomoto(K, T, delta_0); raises ValueError when the record does not excite the yaw."""
    t, r, delta = (np.asarray(a, dtype=float) for a in (t, r, delta))
    if len(t) < 10 or np.ptp(delta) < 1e-6:
        raise ValueError('no rudder motion to identify from')
    dt = np.diff(t)
    int_r = np.concatenate([[0.0], np.cumsum(0.5 * (r[1:] + r[:-1]) * dt)])
    int_d = np.concatenate([[0.0], np.cumsum(0.5 * (delta[1:] + delta[:-1]) * dt)])
    A = np.column_stack([int_d, t - t[0], -int_r])
    a, b, c = np.linalg.lstsq(A, r - r[0], rcond=None)[0]   # a = K/T, b = K d0/T, c = 1/T
    if not c > 0.0:
        raise ValueError(f'identified an unstable or neutral model (1/T = {c:g})')
    T = 1.0 / c
    K = a * T
    return Nomoto(K=K, T=T, bias=b / a if a != 0 else 0.0)


def pid_gains(model, natural_frequency, damping=1.0, integral_ratio=0.1):
    """Kp, Kd, Ki of delta = Kp e + Kd (r_d - r) + Ki int(e) placing the closed-loop poles of
    the Nomoto ship at natural_frequency (critically damped by default); Ki = Kp wn / 10."""
    wn, K, T = natural_frequency, model.K, model.T
    kp = wn * wn * T / K
    kd = max(0.0, (2.0 * damping * wn * T - 1.0) / K)
    ki = integral_ratio * wn * kp
    return kp, kd, ki

