"""scripts/bench figure: the hydrofoil model's cost per RK4 step (library mode), calm and P-W2."""
import time

from vessel_sim.simulation import Simulation

P_W2 = {'waves': {'type': 'irregular', 'spectrum': 'ittc', 'significant_height': 1.2192,
                  'peak_period': 5.5, 'components': 200, 'omega_min': 0.3, 'omega_max': 3.0,
                  'direction': 0.0}}


def _cost(environment, steps=2000):
    sim = Simulation.from_config('hydrofoil', seed=1, environment=environment)
    for _ in range(10):
        sim.step()
    t0 = time.perf_counter()
    for _ in range(steps):
        sim.step()
    return (time.perf_counter() - t0) / steps * 1e6


def bench():
    """[(label, microseconds per RK4 step)]: calm water and the 200-component irregular sea."""
    calm, sea = _cost(None), _cost(P_W2)
    return [('hydrofoil: us per RK4 step, calm water', round(calm, 1)),
            ('hydrofoil: us per RK4 step, irregular sea of 200 components (P-W2)', round(sea, 1))]
