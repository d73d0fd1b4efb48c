"""A run's measures come from the columns it kept in memory while it ran (tools/run.py
run_library): for every reference scenario they equal the measures computed from its bag read
back, and so does every column of every topic."""
import json

import numpy as np
import pytest

from library_runs import REFERENCE
from vessel_sim import registry
from vessel_sim.bag.series import read_series
from vessel_sim.scenario import load_scenario
from vessel_sim.tools.run import run_library, summarise

# twice its check run: long enough for each vessel's measures to exist (the ROV's settle after
# 30 s)
DURATION = {name: 2 * m.reference.check for name, m in registry.vessels().items()}


@pytest.mark.parametrize('vessel', sorted(REFERENCE))
def test_memory_and_bag_give_the_same_measures(vessel, tmp_path):
    world = load_scenario(REFERENCE[vessel], [f'duration={DURATION[vessel]:g}', 'plots=null'])
    memory, wall = run_library(world, str(tmp_path / 'run'), show_progress=False)
    bag = read_series(str(tmp_path / 'run' / 'bag'))
    assert set(memory) == set(bag)
    for topic, columns in bag.items():
        assert list(memory[topic]) == list(columns), topic
        for key in columns:
            np.testing.assert_array_equal(memory[topic][key], columns[key], err_msg=key)
    a = summarise(world, memory, str(tmp_path / 'a'), wall)
    b = summarise(world, bag, str(tmp_path / 'b'), wall)
    assert a['metrics'] and json.dumps(a['metrics']) == json.dumps(b['metrics'])
    assert any(v is not None for v in a['metrics'].values())
