"""Heading autopilot: course keeping and course changing (plain Python, no ROS).

- Reference model: second-order, critically damped filter of the heading setpoint with the
  turn rate limited to `max_turn_rate` (course changes at a set rate of turn), giving the
  desired heading, rate and rate derivative.
- Control: Nomoto feedforward (T r_d' + r_d)/K plus PID on the heading error, the gains placed
  from the first-order Nomoto model (K, T) at the current speed (laws/nomoto.py): the closed
  loop is critically damped at natural frequency wn = wn' U/L.
- Rudder limit and rate awareness: the order is clamped to +-rudder_max and moves at most
  rudder_rate per second (what the steering gear can follow); anti-windup by conditional
  integration: the integral does not grow while the order is limited in the error's direction.
Angles in rad, rudder in the ROS sign (positive turns the bow to starboard).
"""
import math

from vessel_sim.parameters import ParameterError

from .nomoto import Nomoto, pid_gains


def _wrap(a):
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def _positive(name, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or \
            not math.isfinite(value) or value <= 0.0:
        raise ParameterError(name, value, '> 0')
    return float(value)


class HeadingAutopilot:
    def __init__(self, k_prime, t_prime, length, natural_frequency_prime=0.9, damping=1.0,
                 reference_ratio=0.8, max_turn_rate_prime=0.2, rudder_max=math.radians(35.0),
                 rudder_rate=math.radians(2.32), min_speed=0.5):
        self.k_prime = _positive('k_prime', k_prime)
        self.t_prime = _positive('t_prime', t_prime)
        self.length = _positive('length', length)
        self.wn_prime = _positive('natural_frequency_prime', natural_frequency_prime)
        self.damping = _positive('damping', damping)
        self.reference_ratio = _positive('reference_ratio', reference_ratio)
        self.turn_rate_prime = _positive('max_turn_rate_prime', max_turn_rate_prime)
        self.rudder_max = _positive('rudder_max', rudder_max)
        self.rudder_rate = _positive('rudder_rate', rudder_rate)
        self.min_speed = _positive('min_speed', min_speed)
        self.psi_d = None
        self.r_d = 0.0
        self.integral = 0.0
        self.order = 0.0
        self.last_t = None

    def reset(self, heading, yaw_rate=0.0, rudder=0.0):
        self.psi_d, self.r_d, self.integral, self.order = heading, yaw_rate, 0.0, rudder
        self.last_t = None

    def update(self, t, heading, yaw_rate, speed, setpoint, max_turn_rate=0.0):
        """Rudder order [rad] at time t from the measured heading, yaw rate and speed through
        the water, for the heading setpoint (max_turn_rate 0 = the default scaled with speed)."""
        if self.psi_d is None:
            self.reset(heading, yaw_rate)
        dt = 0.0 if self.last_t is None else max(0.0, t - self.last_t)
        self.last_t = t
        U = max(speed, self.min_speed)
        model = Nomoto.from_nondimensional(self.k_prime, self.t_prime, U, self.length)
        wn = self.wn_prime * U / self.length
        kp, kd, ki = pid_gains(model, wn, self.damping)
        r_max = max_turn_rate if max_turn_rate > 0.0 else self.turn_rate_prime * U / self.length

        # reference model (semi-implicit Euler at the control step)
        wr = self.reference_ratio * wn
        accel = wr * wr * _wrap(setpoint - self.psi_d) - 2.0 * wr * self.r_d
        r_prev = self.r_d
        self.r_d = max(-r_max, min(r_max, self.r_d + accel * dt))
        dr_d = (self.r_d - r_prev) / dt if dt > 0.0 else 0.0   # as limited
        self.psi_d = (self.psi_d + self.r_d * dt) % (2.0 * math.pi)

        error = _wrap(self.psi_d - heading)
        feedforward = (model.T * dr_d + self.r_d) / model.K
        raw = feedforward + kp * error + kd * (self.r_d - yaw_rate) + ki * self.integral
        order = max(-self.rudder_max, min(self.rudder_max, raw))
        if dt > 0.0:
            step = self.rudder_rate * dt
            order = max(self.order - step, min(self.order + step, order))
        limited = abs(order - raw) > 1e-12
        if not limited or (raw - order) * error < 0.0:
            self.integral += error * dt
        self.order = order
        return order
