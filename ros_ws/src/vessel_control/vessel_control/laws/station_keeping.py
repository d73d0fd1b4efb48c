"""ROV station keeping: the seed's robust per-axis law and the DVL dead-reckoning navigation it
runs on. Pure Python, no ROS; it sees only sensor values, never the plant's truth.

Control law (docs/rov.md#control-law). The seed designs, per axis, a PD-like thrust
f = -K1 e1 - K2 e2 (e1 position error, e2 velocity error) with K = M k scaled by the identified
inertia M, from a Lyapunov function V = e'Pe with V' <= -2 a V + E: exponential convergence at
rate a into a set whose size E grows with the unmodelled force. Its gain formulas are only partly
legible (k1 = 2 a d1, k2 = 2 l, ...). Here the gains are set from the one design rate a per
axis, and an integral term is added because a steady current is a constant force F (in sway at
0.3 m/s of cross current 31 N one way, 48 N the other: the identified drag depends on the
direction, docs/rov.md#direction-dependent-drag) that a PD law would only resist with a standing
offset of F / (M k1):

    f = M (-k1 e1 - k2 e2 - ki int e1),   k1 = 3 a^2, k2 = 3 a, ki = a^3

which puts the three closed-loop poles of the inertia (drag neglected, it only adds damping) at
s = -a, the exponential rate the seed's design asks for. The integral is the current estimate:
M ki int(e1) converges to minus the steady disturbance force. Horizontal errors and integrals are
kept in NED (the current is fixed in NED, so its integral stays valid when the heading changes)
and rotated into body axes by the estimated heading; depth and heading errors are per axis, the
heading error wrapped to (-pi, pi]. Anti-windup: the integral stops growing in a direction that
would deepen an allocator saturation, and is bounded by `integral_limit` (force units).

Output: body FRD generalised force [X, Y, Z, N] (the ROS node converts it to a FLU wrench).
"""
import math
from dataclasses import dataclass

import numpy as np

from vessel_sim.models.base import rotation_ned_from_body, wrap_angle


def gains_for_rate(a):
    """(k1, k2, ki) placing the per-axis closed-loop poles of M e'' = f at s = -a (triple)."""
    return 3.0 * a * a, 3.0 * a, a ** 3


@dataclass
class NavState:
    """Navigation estimate: NED position with depth, heading, NED velocity, heading rate."""
    north: float
    east: float
    depth: float
    heading: float
    velocity: np.ndarray     # NED [m/s]
    heading_rate: float      # [rad/s]
    dvl_valid: bool          # False: no bottom-lock sample within the timeout (position held)


@dataclass
class Setpoint:
    north: float
    east: float
    depth: float
    heading: float


class StationKeepingLaw:
    """Per-axis robust law for surge, sway, heave, yaw. `inertia` = (m_u, m_v, m_w, I_r),
    `rate` = design rate a per axis [1/s], `integral_limit` = bound of each integral's force
    contribution [N, N, N, N m]."""

    def __init__(self, inertia, rate, integral_limit):
        self.inertia = _positive_vector('inertia', inertia)
        self.rate = _positive_vector('rate', rate)
        self.integral_limit = _positive_vector('integral_limit', integral_limit)
        g = np.array([gains_for_rate(a) for a in self.rate])
        self.k1, self.k2, self.ki = g[:, 0], g[:, 1], g[:, 2]
        # Integral state bound from the force bound; the NED north/east integrals act through
        # either horizontal inertia depending on heading, the mean is close enough for a bound.
        m_u, m_v, m_w, i_r = self.inertia
        m_h = 0.5 * (m_u + m_v)
        self._integral_bound = self.integral_limit / (self.ki * np.array([m_h, m_h, m_w, i_r]))
        self.reset()

    def reset(self):
        self.integral = np.zeros(4)   # int of [north, east, depth, heading] errors
        self._last_t = None

    def errors(self, nav, sp):
        """Position-like errors [north, east, depth, heading] (heading wrapped)."""
        return np.array([nav.north - sp.north, nav.east - sp.east, nav.depth - sp.depth,
                         wrap_angle(nav.heading - sp.heading)])

    def update(self, t, nav, sp, saturated_scale=1.0):
        """Body FRD [X, Y, Z, N] demand at time t. `saturated_scale` is the allocator's last
        scale (< 1 when the previous demand was beyond the thrusters' reach)."""
        e1 = self.errors(nav, sp)
        e2 = np.array([nav.velocity[0], nav.velocity[1], nav.velocity[2], nav.heading_rate])
        if self._last_t is not None and t > self._last_t:
            candidate = self.integral + e1 * (t - self._last_t)
            if saturated_scale < 1.0:   # anti-windup: only integrate where it unloads the demand
                candidate = np.where(np.abs(candidate) > np.abs(self.integral), self.integral,
                                     candidate)
            self.integral = np.clip(candidate, -self._integral_bound, self._integral_bound)
        self._last_t = t
        accel = -(self.k1 * e1 + self.k2 * e2 + self.ki * self.integral)
        # Horizontal acceleration demand NED -> body, then each axis times its inertia.
        c, s = math.cos(nav.heading), math.sin(nav.heading)
        return self.inertia * np.array([c * accel[0] + s * accel[1], -s * accel[0] + c * accel[1],
                                        accel[2], accel[3]])


class DeadReckoning:
    """DVL dead reckoning as the seed's vehicle navigates: integrate the bottom-track velocity
    rotated into NED by the measured attitude; depth from the absolute pressure; heading from the
    compass, optionally blended with the yaw-rate gyro by a complementary filter (crossover
    `heading_crossover` [rad/s]; None = compass alone)."""

    def __init__(self, water_density=1025.0, gravity=9.80665, atmospheric_pressure=101325.0,
                 heading_crossover=None, dvl_timeout=1.0, north=0.0, east=0.0):
        self.rho_g = water_density * gravity
        self.atmospheric_pressure = atmospheric_pressure
        self.heading_crossover = heading_crossover
        self.dvl_timeout = dvl_timeout
        self.north, self.east, self.depth = north, east, 0.0
        self.roll = self.pitch = 0.0
        self.heading = None
        self.heading_rate = 0.0
        self.velocity = np.zeros(3)
        self._t = None          # time the position has been integrated to
        self._t_imu = None
        self._t_dvl = None

    # ---- measurements ------------------------------------------------------------------------
    def imu(self, t, roll, pitch, heading, angular_velocity):
        """Inclinometer roll/pitch, compass heading (None when invalid), body rates p, q, r."""
        self.predict(t)
        p, q, r = angular_velocity
        self.roll, self.pitch = roll, pitch
        cp = math.cos(pitch)
        rate = (q * math.sin(roll) + r * math.cos(roll)) / cp if abs(cp) > 1e-3 else r
        self.heading_rate = rate
        dt = 0.0 if self._t_imu is None else max(0.0, t - self._t_imu)
        self._t_imu = t
        if self.heading is None:
            if heading is not None:
                self.heading = heading
            return
        if self.heading_crossover is None:
            if heading is not None:
                self.heading = heading
            return
        predicted = self.heading + rate * dt
        if heading is not None:
            gain = min(1.0, self.heading_crossover * dt)
            predicted += gain * wrap_angle(heading - predicted)
        self.heading = predicted % (2.0 * math.pi)

    def dvl(self, t, velocity_body):
        """Bottom-track velocity over ground, body FRD [m/s] (call only with bottom lock)."""
        self.predict(t)
        if self.heading is None:
            return
        self.velocity = rotation_ned_from_body(self.roll, self.pitch, self.heading) @ \
            np.asarray(velocity_body, dtype=float)
        self._t_dvl = t

    def pressure(self, t, pressure):
        """Absolute pressure [Pa] -> depth = (p - p_atm) / (rho g)."""
        self.depth = (pressure - self.atmospheric_pressure) / self.rho_g

    # ---- estimate ----------------------------------------------------------------------------
    def predict(self, t):
        """Integrate the horizontal position to time t with the latest NED velocity, for at most
        `dvl_timeout` past the last bottom-lock sample (then the position is held)."""
        if self._t is not None and self._t_dvl is not None:
            end = min(t, self._t_dvl + self.dvl_timeout)
            if end > self._t:
                self.north += self.velocity[0] * (end - self._t)
                self.east += self.velocity[1] * (end - self._t)
        if self._t is None or t > self._t:
            self._t = t

    def dvl_valid(self, t):
        return self._t_dvl is not None and t - self._t_dvl <= self.dvl_timeout

    def state(self, t):
        self.predict(t)
        valid = self.dvl_valid(t)
        velocity = self.velocity if valid else np.zeros(3)
        return NavState(north=self.north, east=self.east, depth=self.depth,
                        heading=0.0 if self.heading is None else self.heading,
                        velocity=velocity.copy(), heading_rate=self.heading_rate, dvl_valid=valid)


def _positive_vector(name, values):
    v = np.asarray(values, dtype=float)
    if v.shape != (4,) or not np.all(np.isfinite(v)) or np.any(v <= 0.0):
        raise ValueError(f'{name} must be 4 positive numbers (surge, sway, heave, yaw), '
                         f'got {values!r}')
    return v
