"""Lockstep runs are reproducible: same seed -> the same bytes on every topic; another seed ->
only what the sensor noise touches changes; and the library closed loop (scripts/run --library,
no ROS) writes exactly what the graph writes.

Each vessel's scenario runs as `scripts/run` would (recorder, controllers, plant as processes, in
a ROS domain of its own) and the bags are compared as raw CDR payloads, per topic, in log order.
"""
import os
import subprocess

import pytest

from graph import ROOT, RosGraph
from vessel_sim import registry
from vessel_sim.bag.payloads import differences, payloads

# (scenario, overrides): a short closed loop per vessel, its reference scenario's check run
CASES = {name: (m.reference.scenario, [f'duration={m.reference.check:g}'])
         for name, m in registry.vessels().items()}
# worlds of several vessels, for the library loop's comparison with the graph
WORLDS = {
    'fleet': ('rov_fleet_10', ['duration=5']),
    'mixed': ('mixed_ship_passes_rov', ['duration=20']),
}


@pytest.fixture(scope='module')
def runs(tmp_path_factory):
    """run(vessel, seed, copy) -> {topic: [payload bytes]}; each (vessel, seed, copy) is one
    separate run, made once per module."""
    cache = {}

    def run(vessel, seed, copy=0, library=False):
        if (vessel, seed, copy, library) not in cache:
            scenario, sets = {**CASES, **WORLDS}[vessel]
            tmp = tmp_path_factory.mktemp(f'{vessel}-{seed}-{copy}')
            out = tmp / 'run'
            args = [os.path.join(ROOT, 'scripts', 'run'), scenario, '--out', str(out),
                    '--set', f'seed={seed}', '--set', 'metrics=null', '--set', 'plots=null'] + \
                (['--library'] if library else [])
            for s in sets:
                args += ['--set', s]
            proc = subprocess.run(args, env=RosGraph(tmp).env, capture_output=True, text=True,
                                  timeout=240)
            assert proc.returncode == 0, proc.stderr[-2000:]
            cache[vessel, seed, copy, library] = payloads(out / 'bag')
        return cache[vessel, seed, copy, library]
    return run


@pytest.mark.parametrize('vessel', list(CASES))
def test_same_seed_same_bytes_on_every_topic(runs, vessel):
    first, second = runs(vessel, 1, copy=0), runs(vessel, 1, copy=1)
    assert differences(first, second) == {}
    # the comparison covers the whole graph: plant outputs, commands, clock, diagnostics
    ns = '/' + vessel
    assert {'/clock', '/diagnostics', f'{ns}/odom', f'{ns}/state', f'{ns}/actuators'} <= set(first)
    assert any(t.startswith(f'{ns}/cmd/') for t in first)
    assert all(len(v) > 0 for v in first.values())


@pytest.mark.parametrize('vessel', list(CASES) + list(WORLDS))
def test_library_run_writes_what_the_graph_writes(runs, vessel):
    graph, library = runs(vessel, 1), runs(vessel, 1, library=True)
    assert differences(graph, library) == {}
    assert sum(map(len, library.values())) > 1000


def test_other_seed_changes_only_the_noise(runs):
    a, b = runs('rov', 1), runs('rov', 2)
    assert set(a) == set(b)
    # sensor samples differ from the first one on (the noise)
    for topic in ('/rov/imu/data', '/rov/pressure', '/rov/dvl', '/rov/range', '/rov/altitude'):
        assert a[topic][0] != b[topic][0], topic
    # the same start, the same time base, the same setpoint
    for topic in ('/rov/odom', '/rov/state'):
        assert a[topic][0] == b[topic][0], topic
    assert a['/clock'] == b['/clock']
    assert a['/rov/setpoint/pose'] == b['/rov/setpoint/pose']
    # the controller sees other samples, so the closed loop takes another path
    assert a['/rov/odom'][-1] != b['/rov/odom'][-1]
