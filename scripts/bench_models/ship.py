"""scripts/bench figure: the container ship model's cost per RK4 step (library mode), a 35 deg
turn at 12 kn in calm air and in a 12 m/s beam wind (wind adds only the windage term)."""
import math
import time

import numpy as np

from vessel_sim.config import load_vessel_config
from vessel_sim.environment.world import Environment
from vessel_sim.models.base import rk4_step
from vessel_sim.models.ship import ShipModel


def _cost(environment, steps=2000):
    model = ShipModel(load_vessel_config('ship')['model'])
    env = Environment(environment)
    x = model.initial_state({'u': 6.17})
    cmd = {'rudder': np.array([math.radians(35.0)]), 'engine_order': np.array([x[14]])}
    for k in range(10):
        x = rk4_step(model, k * 0.05, x, cmd, env, 0.05)
    t0 = time.perf_counter()
    for k in range(steps):
        x = rk4_step(model, k * 0.05, x, cmd, env, 0.05)
    return (time.perf_counter() - t0) / steps * 1e6


def bench():
    """[(label, microseconds per RK4 step)]."""
    return [('ship: us per RK4 step, 35 deg turn at 12 kn', round(_cost({}), 1)),
            ('ship: us per RK4 step, same in a 12 m/s beam wind',
             round(_cost({'wind': {'speed': 12.0, 'direction': 4.712389}}), 1))]
