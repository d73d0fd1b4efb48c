"""Standard ship manoeuvres as plain-Python command logic, plus a library-mode runner.

Each manoeuvre turns observations (time, heading, yaw rate, speed) into a rudder order (ROS sign:
positive turns the bow to starboard, rad) and an engine order, once per control tick. The same
classes drive the ROS node (`vessel_sim.nodes.manoeuvre`) and `run()` (model + RK4, no ROS),
whose output has the layout of a recorded run (topic -> field -> array) so the metrics of
`vessel_sim.metrics.ship` read both. Definitions follow ITTC 7.5-04-02-01 (turning circle,
zig-zag, spiral, stopping) and IMO MSC.137(76). No ROS imports.
"""
import math
from dataclasses import dataclass

import numpy as np

from .models.base import ParameterError, rk4_step, wrap_angle

SIDES = {'port': -1.0, 'starboard': 1.0}   # sign of a ROS rudder angle turning to that side


@dataclass
class Observation:
    t: float             # [s]
    heading: float       # [rad], clockwise from north
    yaw_rate: float      # [rad/s]
    speed: float         # surge over ground [m/s]
    engine_order: float  # actual steam fraction / engine order [-1, 1]


def _side(side):
    if side not in SIDES:
        raise ParameterError('side', side, 'port or starboard')
    return SIDES[side]


def _angle(name, deg, low, high):
    if not (isinstance(deg, (int, float)) and math.isfinite(deg) and low <= deg <= high):
        raise ParameterError(name, deg, f'[{low}, {high}] deg')
    return math.radians(deg)


class Manoeuvre:
    """Base: holds the engine order found at the start; the rudder at zero until execute."""

    def __init__(self, execute_time=0.0):
        if not (math.isfinite(execute_time) and execute_time >= 0.0):
            raise ParameterError('execute_time', execute_time, '>= 0 s')
        self.execute_time = float(execute_time)
        self.engine = None
        self.heading0 = None

    def command(self, obs):
        """(rudder [rad, ROS sign], engine order) for this tick."""
        if self.engine is None:
            self.engine, self.heading0 = obs.engine_order, obs.heading
        if obs.t < self.execute_time:
            self.heading0 = obs.heading   # heading at execute is the reference
            return 0.0, self.engine
        return self.rudder(obs), self.engine_after(obs)

    def change(self, obs):
        """Heading change since execute, wrapped (for small-angle logic)."""
        return wrap_angle(obs.heading - self.heading0)

    def rudder(self, obs):
        raise NotImplementedError

    def engine_after(self, obs):
        return self.engine


class TurningCircle(Manoeuvre):
    def __init__(self, rudder_deg=35.0, side='port', execute_time=0.0):
        super().__init__(execute_time)
        self.order = _side(side) * _angle('rudder_angle', rudder_deg, 0.0, 35.0)

    def rudder(self, obs):
        return self.order


class ZigZag(Manoeuvre):
    """Kempf zig-zag: rudder to `first_side`; reverse each time the heading change passes the
    check angle in the direction of the rudder."""

    def __init__(self, rudder_deg=20.0, check_deg=20.0, first_side='starboard',
                 execute_time=0.0):
        super().__init__(execute_time)
        self.amplitude = _angle('rudder_angle', rudder_deg, 0.1, 35.0)
        self.check = _angle('check_angle', check_deg, 0.1, 90.0)
        self.sign = _side(first_side)

    def rudder(self, obs):
        if self.sign * self.change(obs) >= self.check:
            self.sign = -self.sign
        return self.sign * self.amplitude


class Spiral(Manoeuvre):
    """Dieudonne spiral: a sequence of rudder angles [deg, ROS sign], each held `hold` seconds."""

    def __init__(self, rudder_steps_deg, hold=600.0, execute_time=0.0):
        super().__init__(execute_time)
        if not rudder_steps_deg:
            raise ParameterError('rudder_steps', rudder_steps_deg, 'a non-empty list')
        self.steps = [_angle('rudder_steps', d, -35.0, 35.0) for d in rudder_steps_deg]
        if not (math.isfinite(hold) and hold > 0.0):
            raise ParameterError('hold', hold, '> 0 s')
        self.hold = float(hold)

    def step_index(self, t):
        return min(int((t - self.execute_time) // self.hold), len(self.steps) - 1)

    def rudder(self, obs):
        return self.steps[self.step_index(obs.t)]


class ReverseSpiral(Spiral):
    """Bech reverse spiral: steer to a sequence of yaw rates [deg/s, positive to starboard]
    with a PI rate controller; the measure is the mean rudder each rate needs."""

    def __init__(self, rate_steps_deg, hold=600.0, gain=60.0, integral_time=60.0,
                 execute_time=0.0):
        Manoeuvre.__init__(self, execute_time)
        if not rate_steps_deg:
            raise ParameterError('rate_steps', rate_steps_deg, 'a non-empty list')
        self.steps = [_angle('rate_steps', d, -3.0, 3.0) for d in rate_steps_deg]
        if not (math.isfinite(hold) and hold > 0.0):
            raise ParameterError('hold', hold, '> 0 s')
        self.hold, self.gain, self.ti = float(hold), float(gain), float(integral_time)
        self.integral, self.last_t = 0.0, None
        self.limit = math.radians(35.0)

    def rudder(self, obs):
        error = self.steps[self.step_index(obs.t)] - obs.yaw_rate
        dt = 0.0 if self.last_t is None else obs.t - self.last_t
        self.last_t = obs.t
        raw = self.gain * (error + self.integral / self.ti)
        if abs(raw) < self.limit or raw * error < 0.0:    # anti-windup: freeze at the limit
            self.integral += error * dt
        return max(-self.limit, min(self.limit, self.gain * (error + self.integral / self.ti)))


class CrashStop(Manoeuvre):
    """Full astern at execute, rudder amidships."""

    def rudder(self, obs):
        return 0.0

    def engine_after(self, obs):
        return -1.0


def make_manoeuvre(kind, **kw):
    kinds = {'turning': TurningCircle, 'zigzag': ZigZag, 'spiral': Spiral,
             'reverse_spiral': ReverseSpiral, 'crash_stop': CrashStop}
    if kind not in kinds:
        raise ParameterError('manoeuvre', kind, 'one of ' + ', '.join(sorted(kinds)))
    return kinds[kind](**kw)


def run(model, env, manoeuvre, initial, duration, dt=None, control_rate=10.0,
        namespace='/ship'):
    """Library-mode run of a manoeuvre (model + RK4, commands held between control ticks).
    Returns series shaped like a recording: {ns/state: {...}, ns/actuators: {...}}."""
    dt = dt or model.default_dt
    x = model.initial_state(initial)
    n_steps = int(round(duration / dt))
    every = max(1, int(round(1.0 / (control_rate * dt))))
    rows = np.zeros((n_steps + 1, 11))
    cmd = model.default_command()
    t = 0.0
    for k in range(n_steps + 1):
        t = k * dt
        if k % every == 0:
            obs = Observation(t, x[5], x[11], x[6], x[14])
            rudder, engine = manoeuvre.command(obs)
            cmd = {'rudder': np.array([rudder]), 'engine_order': np.array([engine])}
        act = model.actuator_state(x, cmd)
        rows[k] = (t, x[0], x[1], x[5], x[6], x[7], x[11], act['surfaces']['rudder'],
                   x[15], x[14], cmd['rudder'][0])
        if k < n_steps:
            x = rk4_step(model, t, x, cmd, env, dt)
    cols = rows.T
    state = {'t': cols[0], 'north': cols[1], 'east': cols[2], 'heading': cols[3],
             'surge': cols[4], 'sway': cols[5], 'yaw_rate': cols[6]}
    actuators = {'t': cols[0], 'surfaces.rudder': cols[7], 'shaft_speed': cols[8],
                 'engine_order': cols[9]}
    commands = {'t': cols[0], 'rudder': cols[10]}
    return {f'{namespace}/state': state, f'{namespace}/actuators': actuators,
            f'{namespace}/cmd/control_surfaces': commands}
