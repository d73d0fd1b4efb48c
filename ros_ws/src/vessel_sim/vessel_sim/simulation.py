"""A vessel simulation without ROS: model + environment + sensors + commands, stepped with RK4.

The plant node is a thin shell around this class; batch and Monte Carlo runs use it directly:

    sim = Simulation.from_config('rov', seed=1, initial={'down': 5.0})
    sim.set_command({'thrusters': [10, 10, 0, 0]})
    for _ in range(1000):
        for name, meas in sim.sample_sensors():
            ...
        sim.step()

Time is kept as an integer step counter so that sample instants are exact (t_ns = k * dt_ns).
"""
import numpy as np

from .commands import check_command
from .config import load_vessel_config
from .environment.world import Environment
from .models.base import rk4_step
from .parameters import ParameterError
from .registry import model_class
from .sensors.factory import make_sensors


class Simulation:
    def __init__(self, model, env, sensors, x0, dt):
        if not dt > 0.0:
            raise ParameterError('dt', dt, '> 0')
        self.model, self.env, self.sensors = model, env, sensors
        self.dt = float(dt)
        self.dt_ns = int(round(dt * 1e9))
        self.x = np.array(x0, dtype=float)
        self.k = 0
        self.cmd = model.initial_command(self.x)
        self.sensor_every = {}
        for name, sensor in sensors.items():
            every = sensor.period / self.dt
            if every < 1.0 - 1e-9 or abs(every - round(every)) > 1e-6:
                raise ParameterError(f'sensors.{name}.rate', sensor.rate,
                                     f'a rate whose period is a multiple of dt = {self.dt:g} s')
            self.sensor_every[name] = int(round(every))

    @classmethod
    def from_config(cls, vessel, seed=0, overrides=None, initial=None, environment=None, dt=None,
                    params_file=None, environment_seed=None):
        """`seed` seeds the sensors' noise, `environment_seed` (default: the same) the world's
        random elements (wave phases, the current's slow variation)."""
        cfg = load_vessel_config(vessel, params_file, overrides)
        try:
            model = model_class(vessel)(cfg.get('model') or {})
        except ParameterError as e:   # name it as the user writes it: model.<key>
            raise ParameterError(e.name if e.name.startswith('model.') else f'model.{e.name}',
                                 e.value, e.allowed) from None
        env_cfg = dict(cfg.get('environment') or {})
        env_cfg.update(environment or {})
        env = Environment(env_cfg, seed=seed if environment_seed is None else environment_seed)
        sensors = make_sensors(cfg.get('sensors') or {}, seed)
        init = dict(cfg.get('initial') or {})
        init.update(initial or {})
        x0 = model.initial_state(init)
        return cls(model, env, sensors, x0, dt or model.default_dt)

    @property
    def t(self):
        return self.k * self.dt

    @property
    def t_ns(self):
        return self.k * self.dt_ns

    def set_command(self, values):
        """Validate and apply command values; returns clamp notes, raises CommandRejected."""
        accepted, notes = check_command(self.model.command_fields, values)
        self.cmd.update(accepted)
        return notes

    def due_sensors(self):
        return [n for n, every in self.sensor_every.items() if self.k % every == 0]

    def truth(self):
        return self.model.truth(self.t, self.x, self.cmd, self.env)

    def sample_sensors(self, names=None, truth=None):
        """[(name, measurement or None)] for the sensors due at this step (or `names`), from
        `truth` (default: the truth of this step)."""
        names = self.due_sensors() if names is None else names
        if not names:
            return []
        truth = self.truth() if truth is None else truth
        return [(n, self.sensors[n].sample(truth, self.env)) for n in names]

    def step(self):
        self.x = rk4_step(self.model, self.t, self.x, self.cmd, self.env, self.dt)
        self.k += 1
        if not np.all(np.isfinite(self.x)):
            raise FloatingPointError(f'non-finite state at t = {self.t:.3f} s')
