"""The interface every vessel model implements (the equations they share: models/equations.py).

No ROS imports here: models are plain Python so they can run as a library (batch and Monte Carlo
runs) and be unit-tested without a ROS graph.

State layout (all models): x[0:6] = eta = [north, east, down, roll, pitch, heading] in NED with ZYX
Euler angles; x[6:12] = nu = [u, v, w, p, q, r] body FRD velocities relative to the earth; x[12:]
model-specific states (actuator positions, shaft speeds, tank contents...). Degrees of freedom a
model does not have keep zero derivatives.
"""
from dataclasses import dataclass, field

import numpy as np

from ..parameters import ParameterError, ParamReader


@dataclass
class CommandField:
    """One commanded quantity a model accepts: size 1 for a scalar, n for an array."""
    size: int
    low: float
    high: float
    default: float = 0.0
    integer: bool = False  # e.g. a valve line-up


@dataclass
class Truth:
    """Ground truth at one instant, the input of every emulated sensor. SI, NED/FRD."""
    t: float
    position: np.ndarray            # NED [m]
    euler: np.ndarray               # roll, pitch, heading [rad]
    velocity: np.ndarray            # body FRD, relative to the earth [m/s]
    angular_velocity: np.ndarray    # body FRD p, q, r [rad/s]
    specific_force: np.ndarray      # body FRD, accelerometer reading without noise [m/s^2]
    water_velocity: np.ndarray      # body FRD velocity relative to the water [m/s]
    extra: dict = field(default_factory=dict)  # model-specific (e.g. hydrofoil sensor height)


class VesselModel:
    """Base class. Subclasses set `name`, `default_dt`, `command_fields`, `extra_state_names` and
    implement `derivatives`; they may override `initial_state`, `actuator_state`, `events`."""

    name = 'base'
    default_dt = 0.01
    command_fields: dict = {}
    extra_state_names: tuple = ()

    def __init__(self, params):
        self.params = dict(params)

    # ---- parameters -------------------------------------------------------------------------
    def param(self, key, low=None, high=None, low_open=False):
        """A required number in [low, high] (open at low on request): ParamReader.number."""
        return ParamReader(self.params).number(key, None, low, high, low_open=low_open)

    # ---- state ------------------------------------------------------------------------------
    @property
    def state_size(self):
        return 12 + len(self.extra_state_names)

    def initial_state(self, initial=None):
        """Initial state from a dict with any of north, east, down, roll, pitch, heading, u, v, w,
        p, q, r and the model's extra state names (SI, rad)."""
        initial = dict(initial or {})
        names = ('north', 'east', 'down', 'roll', 'pitch', 'heading',
                 'u', 'v', 'w', 'p', 'q', 'r') + tuple(self.extra_state_names)
        x = np.zeros(self.state_size)
        for i, n in enumerate(names):
            if n in initial:
                x[i] = float(initial.pop(n))
        if initial:
            raise ParameterError('initial.' + sorted(initial)[0], None,
                                 'one of ' + ', '.join(names))
        return x

    def default_command(self):
        return {k: np.full(f.size, f.default) for k, f in self.command_fields.items()}

    def initial_command(self, x):
        """The command in force from the initial state x until a first command arrives: the
        defaults unless a model holds some of its initial state (e.g. the ship's steam)."""
        return self.default_command()

    def safe_command(self, cmd):
        """Values the plant applies when a command topic goes stale (`command_timeout`), given
        the command in force: the defaults (surfaces and flaps neutral, thrusters zero, pump
        off) unless a model keeps some (e.g. the ship's engine order)."""
        return self.default_command()

    # ---- dynamics ---------------------------------------------------------------------------
    # A model's equations are numba-compiled functions (models/jit.py): `kernels` = (rates, step)
    # with rates(t, x, *args) -> dx/dt and step(t, x, dt, *args) -> the state after one RK4 step
    # (before post_step); `kernel_args` gives their other arguments from a command (held over the
    # step) and the environment. `derivatives` and `step` are built on them, so each model's
    # equations exist once.
    kernels = None

    def kernel_args(self, cmd, env):
        raise NotImplementedError

    def derivatives(self, t, x, cmd, env):
        """d x / dt (array) at state x under the command `cmd`."""
        return self.kernels[0](float(t), np.asarray(x, dtype=float), *self.kernel_args(cmd, env))

    def step(self, t, x, cmd, env, dt):
        """One fixed-step classical Runge-Kutta step with the command held over the step, then
        post_step."""
        return self.post_step(self.kernels[1](float(t), np.asarray(x, dtype=float), float(dt),
                                              *self.kernel_args(cmd, env)))

    def post_step(self, x):
        """Called after each integration step (e.g. wrap heading). Returns the state."""
        x[5] = x[5] % (2.0 * np.pi)
        return x

    # ---- outputs ----------------------------------------------------------------------------
    def truth(self, t, x, cmd, env):
        """Ground truth for sensors; specific force from the model's own acceleration:
        f = nu_dot + omega x v - R' (0, 0, g) (body axes), water velocity v - R' v_c."""
        from .products import truth_vectors     # compiled: this module imports no numba
        x = np.asarray(x, dtype=float)
        xdot = self.derivatives(t, x, cmd, env)
        vectors = truth_vectors(float(t), x, xdot, env.gravity, env.current_terms)
        s = x[0:12].copy()
        return Truth(t=t, position=s[0:3], euler=s[3:6], velocity=s[6:9],
                     angular_velocity=s[9:12], specific_force=vectors[0:3],
                     water_velocity=vectors[3:6], extra=self.truth_extra(t, x, xdot, env))

    def truth_extra(self, t, x, xdot, env):
        """Model-specific ground truth (Truth.extra) at state x with derivative xdot."""
        return {}

    def actuator_state(self, t, x, cmd, env):
        """Dict of vessel_msgs/ActuatorState fields (SI, ROS sign convention) at time t, state x,
        under `cmd` in `env`."""
        return {}

    def events(self, t, x, env):
        """List of (level, name, message) for conditions to report on /diagnostics."""
        return []


def rk4_step(model, t, x, cmd, env, dt):
    """One fixed-step classical Runge-Kutta step with the command held over the step."""
    return model.step(t, x, cmd, env, dt)

