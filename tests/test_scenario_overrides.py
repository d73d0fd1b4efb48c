"""`--set` in a world of several vessels: a vessel key set at the world level (plots, metrics,
model.*, sensors.*) applies to every vessel, a set of one vessel's key wins over it, and a
misspelt key is still an error naming it."""
import json
import os
import subprocess

import pytest

from graph import ROOT, RosGraph
from vessel_sim.models.base import ParameterError
from vessel_sim.scenario import load_scenario


def test_a_world_level_set_applies_to_every_vessel_and_one_vessels_own_wins():
    w = load_scenario('mixed_ship_passes_rov', [
        'vessels.1.plots=vessel_sim.plots.rov:station_keeping', 'plots=null', 'metrics=null',
        'model.tether_length=90.0', 'vessels.0.model={}'])
    ship, rov = w['vessels']
    assert ship['plots'] is None and ship['metrics'] is None
    assert rov['plots'] == 'vessel_sim.plots.rov:station_keeping' and rov['metrics'] is None
    assert rov['model'] == {'tether_length': 90.0} and ship['model'] == {}


def test_a_misspelt_world_key_is_named():
    with pytest.raises(ParameterError, match="'plotz'"):
        load_scenario('mixed_ship_passes_rov', ['plotz=null'])


def test_plots_off_for_the_whole_world_from_the_command_line(tmp_path):
    out = tmp_path / 'run'
    proc = subprocess.run([os.path.join(ROOT, 'scripts', 'run'), 'mixed_ship_passes_rov',
                           '--library', '--out', str(out), '--set', 'duration=2', '--set',
                           'plots=null'], env=RosGraph(tmp_path).env, capture_output=True,
                          text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    summary = json.loads((out / 'summary.json').read_text())
    assert summary['plots'] == [] and set(summary['vessels']) == {'ship', 'rov'}
    assert not list(out.rglob('*.png'))
    assert summary['vessels']['rov']['metrics']          # the measures are still there
