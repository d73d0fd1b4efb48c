"""A campaign on a local Dask cluster (scripts/campaign): every case ends with a row, a failed
case with the tail of its log, even when a worker is killed in mid-campaign (the scheduler gives
its case to another worker: a library case runs inside the worker's process); a rerun skips what
is done."""
import glob
import os
import signal
import subprocess
import time

import pandas as pd

from graph import ROOT, RosGraph


def campaign(args, env, out):
    return subprocess.Popen([os.path.join(ROOT, 'scripts', 'campaign'), 'rov_station_keeping',
                             '--library', '--workers', '2', '--out', str(out), *args], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def running_cases(out):
    """{worker pid: case} of the library cases under way, from the first line of each case's
    log ('case KEY in process PID on HOST'; the log goes when its case ends)."""
    found = {}
    for path in glob.glob(str(out / 'runs' / '*' / 'logs' / 'case.log')):
        try:
            with open(path) as f:
                words = f.readline().split()
        except OSError:
            continue
        if len(words) >= 5 and words[0] == 'case':
            found[int(words[4])] = words[1]
    return found


def test_every_case_ends_with_a_row_when_a_worker_is_killed(tmp_path):
    env = RosGraph(tmp_path).env
    out = tmp_path / 'c'
    proc = campaign(['--seeds', '1-6', '--set', 'duration=30',
                     '--grid', 'model.inertia_sway=130.0,-5.0'], env, out)
    deadline = time.monotonic() + 120
    killed = None
    while killed is None and time.monotonic() < deadline and proc.poll() is None:
        running = running_cases(out)
        if running:
            killed = next(iter(running))
            os.kill(killed, signal.SIGKILL)          # the worker dies in mid-case
        time.sleep(0.05)
    assert killed is not None, 'no case seen running'
    stdout, stderr = proc.communicate(timeout=300)
    assert proc.returncode == 0, stderr[-2000:]
    assert not os.path.exists(f'/proc/{killed}')     # its worker is gone, and was replaced
    rows = pd.read_csv(out / 'results.csv')
    assert len(rows) == 12 and rows['case'].is_unique
    good = rows[rows['model.inertia_sway'] == 130.0]
    bad = rows[rows['model.inertia_sway'] == -5.0]
    assert set(good['status']) == {'ok'} and good['position_error_rms_m'].notna().all()
    assert set(bad['status']) == {'failed'}
    assert bad['log_tail'].str.contains("invalid parameter 'model.inertia_sway'").all()
    assert (out / 'results.parquet').exists() and (out / 'summary.md').exists()
    assert 'position_error_rms_m' in (out / 'summary.md').read_text()
    # a rerun skips the six cases done (and runs the six failed ones again)
    again = campaign(['--seeds', '1-6', '--set', 'duration=30',
                      '--grid', 'model.inertia_sway=130.0,-5.0'], env, out)
    again.communicate(timeout=300)
    assert again.returncode == 0
    rerun = pd.read_csv(out / 'results.csv')
    assert (rerun[rerun['status'] == 'ok']['wall_s'].values ==
            good.sort_values('case')['wall_s'].values).all()


def test_a_case_past_its_timeout_is_stopped_and_recorded(tmp_path):
    env = RosGraph(tmp_path).env
    out = tmp_path / 't'
    proc = campaign(['--seeds', '1', '--set', 'duration=3000', '--case-timeout', '3'], env, out)
    proc.communicate(timeout=120)
    assert proc.returncode == 0
    rows = pd.read_csv(out / 'results.csv')
    assert list(rows['status']) == ['timeout'] and 3.0 <= rows['wall_s'][0] < 20.0
