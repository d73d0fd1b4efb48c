"""Pure-Python closed loop of the submarine plant with its autopilot and trim laws (no ROS), shared
by the submarine tests. The laws see true states here; the node tests go through the sensors."""
import math

import numpy as np

from vessel_sim.config import load_vessel_config
from vessel_sim.environment.world import Environment
from vessel_sim.models.base import rk4_step
from vessel_sim.models.submarine import SubmarineModel
from vessel_control.laws.lqr_depth_pitch import DepthPitchLQR
from vessel_control.laws.trim import TrimController

FT = 0.3048
LB = 0.45359237          # kg per lb of water
CONTROL_DT = 0.1         # [s] the autopilot's and the trim's period


def params(overrides=None):
    return load_vessel_config('submarine', overrides=overrides)['model']


def simulate(duration, autopilot=None, trim=None, depth_change=0.0, change_time=0.0,
             overrides=None, initial=None, rudder=None):
    """Run the loop; returns a dict of arrays sampled at the control rate (depth change [m] is
    relative to the start depth; `rudder(t)` an optional open-loop rudder order [rad])."""
    p = params(overrides)
    model = SubmarineModel(p)
    env = Environment({})
    x = model.initial_state(dict({'down': 500 * FT}, **(initial or {})))
    cmd = model.default_command()
    z0, t, dt = x[2], 0.0, model.default_dt
    n = int(round(CONTROL_DT / dt))
    rows = []
    for k in range(int(round(duration / dt))):
        if k % n == 0:
            order = z0 + (depth_change if t >= change_time else 0.0)
            if autopilot is not None:
                ds, db = autopilot.update(t, x[2], x[8], x[4], x[10], x[6], order)
                cmd['stern_planes'][:] = ds
                cmd['fairwater_planes'][:] = db
            if rudder is not None:
                cmd['rudder'][:] = rudder(t)
            lineup, e_w, e_q = 0, 0.0, 0.0
            if trim is not None:
                d = trim.update(t, x[12], x[13], x[8], x[10], x[4], x[6], x[14], x[11])
                lineup, e_w, e_q = d.lineup, d.heave_velocity_error, d.pitch_rate_error
                cmd['pump_lineup'][:] = lineup
            rows.append([t, x[2] - z0, x[4], x[12], x[13], lineup, e_w, e_q, *x[15:18], x[3]])
        x = rk4_step(model, t, x, cmd, env, dt)
        t += dt
        if not np.all(np.isfinite(x)) or abs(x[4]) > math.radians(60.0):
            break      # diverged: keep what was recorded
    a = np.array(rows)
    names = ('t', 'depth', 'pitch', 'stern', 'fairwater', 'lineup', 'e_w', 'e_q', 'aux', 'fwd',
             'aft', 'roll')
    return {name: a[:, i] for i, name in enumerate(names)}


def lqr(mode='drurey1975', C=10.0, D=3000.0, E=1.0, **kw):
    return DepthPitchLQR(params(), mode, C, D, E, dt=CONTROL_DT, **kw)


def trim_controller(**kw):
    return TrimController(params(), **{'dt': CONTROL_DT, **kw})
