"""scripts/bench figure: the submarine model's cost per RK4 step (library mode: the 6-DOF G&H
equations with the LU-factored acceleration matrix, tanks and surfaces, at 15 kn with the pump
running, so every term is evaluated)."""
import time

from vessel_sim.simulation import Simulation


def bench(steps=2000):
    """(label, microseconds per RK4 step)."""
    sim = Simulation.from_config('submarine', seed=1)
    sim.cmd['pump_lineup'][:] = 4
    sim.cmd['stern_planes'][:] = 0.05
    for _ in range(10):
        sim.step()
    t0 = time.perf_counter()
    for _ in range(steps):
        sim.step()
    us = (time.perf_counter() - t0) / steps * 1e6
    return ('submarine: us per RK4 step (6-DOF G&H, dt 0.02 s)', round(us, 1))
