"""Compile (or load) every model's kernels, on the paths a run takes: scripts/setup runs `warm()`
after a build, so runs and tests start with a warm numba cache (models/jit.py)."""
import glob
import os

from ..registry import vessels
from ..simulation import Simulation

_PACKAGE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def warm():
    for path in glob.glob(os.path.join(_PACKAGE, '*', '__pycache__', '*.nb[ci]')):
        os.remove(path)          # entries of functions since changed or moved
    for vessel, manifest in vessels().items():     # each in its manifest's warm-up conditions
        sim = Simulation.from_config(vessel, initial=manifest.warm.get('initial'),
                                     environment=manifest.warm.get('environment'))
        for _ in range(2):
            sim.sample_sensors()
            sim.step()
        sim.model.derivatives(sim.t, sim.x, sim.cmd, sim.env)
        sim.model.actuator_state(sim.t, sim.x, sim.cmd, sim.env)
        sim.model.events(sim.t, sim.x, sim.env)
