"""Standard ship manoeuvres as plain-Python command logic, plus a library-mode runner.

Each manoeuvre turns observations (heading, yaw rate, speed, engine order) into a rudder order
(ROS sign: positive turns the bow to starboard, rad) and an engine order, once per control tick:
`update(t, obs)`, as every law's control maths is called. The same
classes drive the ROS node (`vessel_sim.nodes.manoeuvre`) and `run()` (model + RK4, no ROS),
whose output has the layout of a recorded run (topic -> field -> array) so the metrics of
`vessel_sim.metrics.ship` read both. Definitions follow ITTC 7.5-04-02-01 (turning circle,
zig-zag, spiral, stopping) and IMO MSC.137(76). No ROS imports.
"""
import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from .models.base import ParameterError, rk4_step, wrap_angle

SIDES = {'port': -1.0, 'starboard': 1.0}   # sign of a ROS rudder angle turning to that side


@dataclass
class Observation:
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

    def update(self, t, obs):
        """(rudder [rad, ROS sign], engine order) for the tick at time t [s]."""
        if self.engine is None:
            self.engine, self.heading0 = obs.engine_order, obs.heading
        if t < self.execute_time:
            self.heading0 = obs.heading   # heading at execute is the reference
            return 0.0, self.engine
        return self.rudder(t, obs), self.engine_after(obs)

    def change(self, obs):
        """Heading change since execute, wrapped (for small-angle logic)."""
        return wrap_angle(obs.heading - self.heading0)

    def rudder(self, t, obs):
        raise NotImplementedError

    def engine_after(self, obs):
        return self.engine


class TurningCircle(Manoeuvre):
    def __init__(self, rudder_deg=35.0, side='port', execute_time=0.0):
        super().__init__(execute_time)
        self.order = _side(side) * _angle('rudder_angle', rudder_deg, 0.0, 35.0)

    def rudder(self, t, obs):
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

    def rudder(self, t, obs):
        if self.sign * self.change(obs) >= self.check:
            self.sign = -self.sign
        return self.sign * self.amplitude


def trailing_slopes(t, y, window):
    """Least-squares slope of y over the trailing `window` seconds at each sample (samples in
    [t_i - window, t_i]); NaN until a whole window lies behind the sample."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    tc, yc = t - t[0], y - y[0]            # centred, so that the running sums stay small

    def running(a):
        return np.concatenate([[0.0], np.cumsum(a)])

    hi = np.arange(1, t.size + 1)
    lo = np.searchsorted(tc, tc - window, side='left')
    n = hi - lo
    (s1, s2, sy, sty) = (c[hi] - c[lo] for c in (running(tc), running(tc * tc), running(yc),
                                                   running(tc * yc)))
    den = n * s2 - s1 * s1
    full = (tc >= window * (1.0 - 1e-12)) & (den > 0.0)
    return np.where(full, (n * sty - s1 * sy) / np.where(full, den, 1.0), np.nan)


def settled(t, y, rate, window):
    """Settling criterion of a spiral step (docs/ship.md#spiral-manoeuvres-and-course-stability):
    during the last `window` seconds the least-squares slope of y over the preceding `window`
    seconds stayed below `rate` in magnitude at every sample. Needs two windows of samples."""
    t = np.asarray(t, float)
    if t.size < 3 or t[-1] - t[0] < 2.0 * window * (1.0 - 1e-12):
        return False
    recent = np.abs(trailing_slopes(t, y, window)[t >= t[-1] - window])
    return bool(np.all(recent < rate))


class StepSequence:
    """Which step of a spiral is on. Without settling (`settle_rate` 0) each step lasts `hold`
    seconds. With settling, a step moves on at the first tick at which the measured quantity
    has `settled` (|slope| below `settle_rate` [unit/s] for `settle_window` s), and at the
    latest after `hold` s, when it is recorded as unsettled. The last step lasts to the end.
    `finished` lists (start, end, settled) per finished step (settled None without settling)."""

    def __init__(self, n_steps, hold, settle_rate=0.0, settle_window=0.0):
        if not (math.isfinite(hold) and hold > 0.0):
            raise ParameterError('hold', hold, '> 0 s')
        if not (math.isfinite(settle_rate) and settle_rate >= 0.0):
            raise ParameterError('settle_rate', settle_rate, '>= 0 (0: fixed hold)')
        if settle_rate > 0.0 and not (math.isfinite(settle_window)
                                      and 0.0 < 2.0 * settle_window <= hold):
            raise ParameterError('settle_window', settle_window, f'(0, hold/2 = {hold / 2}] s')
        self.n, self.hold = n_steps, float(hold)
        self.rate, self.window = float(settle_rate), float(settle_window)
        self.index, self.start, self.finished = 0, None, []
        self._t, self._y = deque(), deque()

    def update(self, t, y):
        """Record the measured quantity y at tick t; returns the step index from this tick on."""
        if self.start is None:
            self.start = t
        if self.index == self.n - 1:
            return self.index
        held = t - self.start >= self.hold - 1e-9
        done = None
        if self.rate > 0.0:
            self._t.append(t)
            self._y.append(y)
            while len(self._t) > 2 and self._t[1] <= t - 2.0 * self.window:
                self._t.popleft()
                self._y.popleft()
            done = settled(self._t, self._y, self.rate, self.window)
        if done or held:
            self.finished.append((self.start, t, done))
            self.index, self.start = self.index + 1, t
            self._t.clear()
            self._y.clear()
        return self.index


class Spiral(Manoeuvre):
    """Dieudonne spiral: a sequence of rudder angles [deg, ROS sign], each held until the yaw
    rate has settled (`settle_rate` [deg/s^2], `settle_window` [s]) or for `hold` s."""

    def __init__(self, rudder_steps_deg, hold=600.0, execute_time=0.0, settle_rate=0.0,
                 settle_window=0.0):
        super().__init__(execute_time)
        if not rudder_steps_deg:
            raise ParameterError('rudder_steps', rudder_steps_deg, 'a non-empty list')
        self.steps = [_angle('rudder_steps', d, -35.0, 35.0) for d in rudder_steps_deg]
        self.sequence = StepSequence(len(self.steps), hold, settle_rate, settle_window)

    def rudder(self, t, obs):
        return self.steps[self.sequence.update(t, math.degrees(obs.yaw_rate))]


class ReverseSpiral(Manoeuvre):
    """Bech reverse spiral: steer to a sequence of yaw rates [deg/s, positive to starboard]
    with a PI rate controller; the measure is the mean rudder each rate needs. A step moves on
    once the rudder order has settled (`settle_rate` [deg/s], `settle_window` [s]) or after
    `hold` s; the order of a tick counts for the step it was computed in."""

    def __init__(self, rate_steps_deg, hold=600.0, gain=60.0, integral_time=60.0,
                 execute_time=0.0, settle_rate=0.0, settle_window=0.0):
        super().__init__(execute_time)
        if not rate_steps_deg:
            raise ParameterError('rate_steps', rate_steps_deg, 'a non-empty list')
        self.steps = [_angle('rate_steps', d, -3.0, 3.0) for d in rate_steps_deg]
        self.sequence = StepSequence(len(self.steps), hold, settle_rate, settle_window)
        self.gain, self.ti = float(gain), float(integral_time)
        self.integral, self.last_t = 0.0, None
        self.limit = math.radians(35.0)

    def rudder(self, t, obs):
        error = self.steps[self.sequence.index] - obs.yaw_rate
        dt = 0.0 if self.last_t is None else t - self.last_t
        self.last_t = t
        raw = self.gain * (error + self.integral / self.ti)
        if abs(raw) < self.limit or raw * error < 0.0:    # anti-windup: freeze at the limit
            self.integral += error * dt
        order = max(-self.limit, min(self.limit, self.gain * (error + self.integral / self.ti)))
        self.sequence.update(t, math.degrees(order))
        return order


class CrashStop(Manoeuvre):
    """Full astern at execute, rudder amidships."""

    def rudder(self, t, obs):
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
            rudder, engine = manoeuvre.update(t, Observation(x[5], x[11], x[6], x[14]))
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
