"""One vessel's plant in the test's process, without ROS: `VesselPlant` (runtime/vessel.py) on the
world's tick engine (runtime/engine.py), as the plant node and the library loop run it, with
every message it publishes kept decoded, per topic."""
from vessel_sim.parameters import ParamReader
from vessel_sim.runtime.engine import Engine
from vessel_sim.runtime.vessel import VesselPlant
from vessel_sim.runtime.world import World


def plant(name, **params):
    """The plant `name` ('/rov') of the plant node's parameters (flat dotted keys; YAML text
    where the node takes text); `plant.published` fills with {topic: [message]}."""
    p = ParamReader(params)
    published = {}
    out = VesselPlant.from_params(
        p, name, lambda topic, o: published.setdefault(topic, []).append(o.message()),
        lambda level, text: None)
    p.finish()
    out.published = published
    return out


def run(plants, duration, sync=None):
    """Step the plants from t = 0 to `duration` [s] of simulated time; `sync(t_ns, final)` is
    called at each grid point between the plants' outputs and their commands, where the
    laws' commands come in."""
    Engine(World(plants), duration, lambda t_ns: None,
           sync or (lambda t_ns, final: None)).run()
