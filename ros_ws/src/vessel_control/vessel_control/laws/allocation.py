"""Thrust allocation: generalised force demand -> thruster thrusts, direction-preserving under
saturation. No ROS imports.

Unconstrained solution (Fossen 2021, Sec. 11.2.2): the weighted pseudo-inverse
f = W^-1 T' (T W^-1 T')^-1 tau, the least-weighted-effort thrusts that give tau exactly.
When that solution violates a thrust bound, every thrust and hence the whole wrench is scaled by
the largest factor s in (0, 1] that brings all thrusts inside their bounds (ArduSub-style
normalisation): the achieved wrench s * tau keeps the demanded direction. Thrusters are never
clipped one by one (that would distort the direction, e.g. turn a pure sway demand into sway plus
yaw). For a square, invertible T (the ROV's 4x4) there is no null space to redistribute into, so
s * tau is exactly where the demand's ray leaves the attainable set.
"""
from dataclasses import dataclass

import numpy as np


@dataclass
class Allocation:
    thrust: np.ndarray      # [N] per thruster, within [thrust_min, thrust_max]
    achieved: np.ndarray    # generalised force T @ thrust (same frame as the demand)
    scale: float            # achieved = scale * demand; 1.0 when feasible
    saturated: bool         # True when the demand had to be scaled down


class ThrustAllocator:
    def __init__(self, configuration, thrust_min, thrust_max, weights=None):
        T = np.asarray(configuration, dtype=float)
        n = T.shape[1]
        self.T = T
        self.thrust_min = np.broadcast_to(np.asarray(thrust_min, dtype=float), (n,)).copy()
        self.thrust_max = np.broadcast_to(np.asarray(thrust_max, dtype=float), (n,)).copy()
        w = np.ones(n) if weights is None else np.asarray(weights, dtype=float)
        if w.shape != (n,) or np.any(~np.isfinite(w)) or np.any(w <= 0.0):
            raise ValueError(f'weights must be {n} positive numbers, got {weights!r}')
        if np.any(self.thrust_min >= 0.0) or np.any(self.thrust_max <= 0.0):
            raise ValueError('thrust bounds must satisfy thrust_min < 0 < thrust_max')
        if np.linalg.matrix_rank(T) < T.shape[0]:
            raise ValueError('configuration matrix has not full row rank: some wrench unreachable')
        w_inv = np.diag(1.0 / w)
        self.pseudo_inverse = w_inv @ T.T @ np.linalg.inv(T @ w_inv @ T.T)

    def update(self, t, demand):
        """The Allocation of a generalised force demand at time t [s] (the same at any t)."""
        tau = np.asarray(demand, dtype=float)
        if tau.shape != (self.T.shape[0],) or not np.all(np.isfinite(tau)):
            raise ValueError(f'wrench demand must be {self.T.shape[0]} finite numbers, '
                             f'got {demand!r}')
        f = self.pseudo_inverse @ tau
        # Largest s <= 1 with thrust_min <= s f <= thrust_max (bounds straddle zero).
        with np.errstate(divide='ignore'):
            ratio = np.where(f > 0.0, self.thrust_max / f,
                             np.where(f < 0.0, self.thrust_min / f, np.inf))
        scale = float(min(1.0, ratio.min()))
        if scale < 1.0:
            f = scale * f
            # Round-off of the division may leave a thrust a hair beyond its bound.
            f = np.minimum(np.maximum(f, self.thrust_min), self.thrust_max)
        return Allocation(thrust=f, achieved=self.T @ f, scale=scale, saturated=scale < 1.0)
