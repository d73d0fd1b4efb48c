"""Pure-Python closed loop of the hydrofoil plant and the foil-height law (no ROS), for tests.

The law sees only the emulated sensors of params/hydrofoil.yaml (vessel_sim.sensors): the height
sensor's range to the local surface and the IMU (vertical gyro, rate gyros, accelerometers with
their second-order dynamics), sampled at the law's period.
"""
import numpy as np

from vessel_control.laws.foil_height import FoilHeightLaw
from vessel_sim.config import load_vessel_config
from vessel_sim.environment.world import Environment
from vessel_sim.models.base import rk4_step
from vessel_sim.models.hydrofoil import FLAPS, HydrofoilModel
from vessel_sim.sensors.factory import make_sensors

FT = 0.3048


def build(model_overrides=None, environment=None, seed=1):
    cfg = load_vessel_config('hydrofoil')
    params = dict(cfg['model'], **(model_overrides or {}))
    env_cfg = dict(cfg['environment'], **(environment or {}))
    return HydrofoilModel(params), Environment(env_cfg, seed=seed), cfg


def run(mode, duration, initial=None, setpoint=(11.5 * FT, 0.0, 0.0), environment=None,
        seed=1, dt=0.025, law_gains=None, model_overrides=None):
    """Returns dict of arrays: t, height_cg (above calm water), pitch, roll, flaps (n x 4),
    accel_up (CG vertical acceleration), accel_bow, submergence (n x 4), sensor."""
    model, env, cfg = build(model_overrides, environment, seed)
    init = dict(cfg['initial'], **(initial or {}))
    x = model.initial_state(init)
    law = FoilHeightLaw(mode, dt=dt, gravity=env.gravity, **(law_gains or {}))
    sensors = make_sensors(cfg['sensors'], seed)
    cmd = model.default_command()
    out = {k: [] for k in ('t', 'height_cg', 'pitch', 'roll', 'flaps', 'accel_up', 'accel_bow',
                           'submergence', 'sensor', 'events')}
    n = int(round(duration / dt))
    bow_arm = sensors['height'].position[0]
    for k in range(n + 1):
        t = k * dt
        tr = model.truth(t, x, cmd, env)
        h_s = sensors['height'].sample(tr, env).range
        imu = sensors['imu'].sample(tr, env)
        flaps = law.update(t, h_s, imu.orientation[0], imu.orientation[1],
                           imu.linear_acceleration, setpoint)
        for f, v in zip(FLAPS, flaps):
            cmd[f][0] = v
        xd = model.derivatives(t, x, cmd, env)
        acc = tr.specific_force
        R3 = np.array([-np.sin(x[4]), np.cos(x[4]) * np.sin(x[3]), np.cos(x[4]) * np.cos(x[3])])
        a_up = -(R3 @ acc + env.gravity)
        out['t'].append(t)
        out['height_cg'].append(-x[2])
        out['pitch'].append(x[4])
        out['roll'].append(x[3])
        out['flaps'].append(np.array(flaps))
        out['accel_up'].append(a_up)
        out['accel_bow'].append(a_up + bow_arm * xd[10])
        out['submergence'].append(tr.extra['foil_submergence'])
        out['sensor'].append(h_s)
        out['events'].append(len(model.events(t, x, env)))
        x = rk4_step(model, t, x, cmd, env, dt)
    return {k: np.array(v) for k, v in out.items()}
