"""Every scenario cut to a few seconds (library mode, the runner's own functions) still writes
its summary and plots; the measures of an event the run did not reach are null, not a number
and not a crash."""
import json

import pytest

from vessel_sim import registry
from vessel_sim.scenario import list_scenarios, load_scenario
from vessel_sim.tools.run import run_library, summarise

CUT = 3.0       # [s] before every scenario's course change, manoeuvre execute or settling time

# scenario -> measures that must be null when the run ends at CUT (the event comes later)
NOT_REACHED = {
    'rov_station_keeping': ['position_error_rms_m', 'heading_error_max_deg'],
    'ship_heading_30stbd_22kn': ['change_deg', 'overshoot_deg', 'settling_time_1deg'],
    'ship_turning_35port_8kn': ['tactical_diameter', 'advance', 'steady_diameter', 'side'],
    'ship_zigzag_10_10_8kn': ['first_overshoot_deg', 'period'],
    'ship_crash_stop_8kn': ['time_to_stop', 'head_reach', 'steady_astern_speed'],
    'submarine_s8_depth_change': ['time_to_new_depth_s', 'overshoot_m'],
    'submarine_s1_vertical_overshoot': ['overshoot_pitch_deg', 'overshoot_depth_ft'],
}


# the package's scenarios, and the reference scenarios of vessels from other packages (paths)
SCENARIOS = sorted(list_scenarios()) + sorted(
    m.reference.scenario for m in registry.vessels().values()
    if m.reference.scenario not in list_scenarios())


@pytest.mark.parametrize('name', SCENARIOS)
def test_a_run_cut_short_writes_its_summary(name, tmp_path):
    world = load_scenario(name, [f'duration={CUT}'])
    series, wall = run_library(world, str(tmp_path), show_progress=False)
    summarise(world, series, str(tmp_path), wall)
    summary = json.loads((tmp_path / 'summary.json').read_text())
    assert summary['duration_s'] == CUT
    for v in world['vessels']:
        entry = summary['vessels'][v['name']]
        if v['metrics']:
            assert isinstance(entry['metrics'], dict) and entry['metrics']
    for plot in summary['plots']:
        assert (tmp_path / plot).stat().st_size > 0
    for key in NOT_REACHED.get(name, []):
        assert summary['metrics'][key] is None, key


def test_the_unreached_list_names_real_scenarios():
    assert set(NOT_REACHED) <= set(list_scenarios())
