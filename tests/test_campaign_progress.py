"""Progress of a campaign (and so of the validation's runs) while its cases run: each run writes
its simulated time to logs/sim_time, the client reads it while it waits on the cases, and the
progress line shows the simulated time done over planned, not only the cases finished."""
import os

from graph import ROOT
from vessel_sim.campaign import engine
from vessel_sim.campaign.spec import Campaign, parse_assignments
from vessel_sim.tools.progress import Progress, SimTimeFile, read_sim_time, sim_time_path


def test_a_run_records_its_simulated_time_at_most_twice_a_second_and_at_its_end(tmp_path):
    path = sim_time_path(str(tmp_path / 'run'))
    assert read_sim_time(path) == 0.0                    # nothing yet
    progress = Progress(100.0, show=False, record=path)
    progress.update(1.0)
    assert read_sim_time(path) == 1.0
    progress.update(2.0)                                 # within the same half second
    assert read_sim_time(path) == 1.0
    progress.close()                                     # the last value, whatever the time
    assert read_sim_time(path) == 2.0
    writer = SimTimeFile(path, every=0.0)
    writer.update(7.5)
    assert read_sim_time(path) == 7.5 and os.listdir(os.path.dirname(path)) == ['sim_time']


def test_the_line_shows_simulated_time_done_over_planned(capsys):
    update = engine.terminal_progress('runs')            # not a terminal here: lines
    update(0, 45, 27_750.0, 111_000.0)
    update(1, 45, 30_000.0, 111_000.0)                   # within the minute: no line
    update(45, 45, 111_000.0, 111_000.0)                 # the end always has its line
    lines = capsys.readouterr().err.splitlines()
    assert lines == ['campaign: 0/45 runs, 27,750/111,000 s simulated (25 %)',
                     'campaign: 45/45 runs, 111,000/111,000 s simulated (100 %)']


def test_simulated_time_advances_before_the_first_case_ends(tmp_path):
    """One library case of 3000 s simulated, stopped by its 4 s timeout: while it runs, the
    client hears its simulated time grow; at the end the planned time is all done."""
    calls = []
    campaign = Campaign(scenario='rov_station_keeping', seeds=[1],
                        sets=parse_assignments(['duration=3000'], '--set'), library=True,
                        case_timeout=4.0)
    rows = engine.run(campaign, str(tmp_path), ROOT, workers=1,
                      progress=lambda *args: calls.append(args))
    assert [r['status'] for r in rows] == ['timeout']
    assert calls[0] == (0, 1, 0.0, 3000.0) and calls[-1] == (1, 1, 3000.0, 3000.0)
    running = [sim for done, _, sim, _ in calls if done == 0]
    assert any(0.0 < sim < 3000.0 for sim in running), running
    assert running == sorted(running)                    # it only grows
