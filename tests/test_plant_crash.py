"""The recorder runs in the plant's process (scripts/run): a SIGKILL of that process in the middle
of a run costs no more than a killed recorder does, the open chunk of at most the last flush
period (1 s of wall time); what was written reads back, gap-free, through the salvage path."""
import os
import signal
import subprocess

import numpy as np

from graph import ROOT, RosGraph
from vessel_sim.bag.reader import Bag
from vessel_sim.bag.series import read_series
from waits import on_disk, wait_until


def _plant_pid(params_file):
    """The pid of the plant process started with `params_file`, or None."""
    for pid in filter(str.isdigit, os.listdir('/proc')):
        try:
            with open(f'/proc/{pid}/cmdline', 'rb') as f:
                cmd = f.read().split(b'\0')
        except OSError:
            continue
        if any(part.endswith(b'/plant') for part in cmd) and params_file.encode() in cmd:
            return int(pid)
    return None


def _last_clock(bag_dir):
    """The newest /clock time [s] readable from the bag as it is on disk now (-1: none yet)."""
    clock = on_disk(bag_dir, ['/clock']).get('/clock', [])
    return float(clock[-1]) if len(clock) else -1.0


def test_a_killed_plant_leaves_a_readable_bag_up_to_its_last_flush(tmp_path):
    env = RosGraph(tmp_path).env
    out = tmp_path / 'run'
    runner = subprocess.Popen(
        [os.path.join(ROOT, 'scripts', 'run'), 'rov_station_keeping', '--out', str(out),
         '--set', 'duration=3000', '--set', 'plots=null'], env=env, stdout=subprocess.PIPE,
        stderr=subprocess.PIPE, text=True)
    params = str(out / 'logs' / 'plant_params.yaml')
    bag = out / 'bag'
    # a flushed chunk with two simulated seconds, then another flush
    assert wait_until(lambda: _last_clock(bag) >= 2.0 or runner.poll() is not None, 120) and \
        runner.poll() is None, 'the bag never had two seconds flushed'
    seen = _last_clock(bag)
    assert wait_until(lambda: _last_clock(bag) > seen or runner.poll() is not None, 30) and \
        runner.poll() is None, f'no flush after the one to {seen} s'
    pid = _plant_pid(params)
    assert pid is not None
    os.kill(pid, signal.SIGKILL)
    _, stderr = runner.communicate(timeout=60)
    assert runner.returncode != 0 and 'plant exited with code -9' in stderr
    assert not (bag / 'metadata.yaml').exists()
    b = Bag(str(bag))
    assert b.problems and 'bag_0.mcap' in b.problems[0]
    series = read_series(b)
    clock = series['/clock']['t']
    assert clock[-1] > seen                # the flush went on while the run did
    np.testing.assert_allclose(np.diff(clock), 0.01, atol=1e-9)     # gap-free from t = 0
    assert clock[0] == 0.0
    for topic in ('/rov/imu/data', '/rov/odom'):
        t = series[topic]['t']
        period = np.diff(t)
        assert t[0] == 0.0 and np.allclose(period, period[0], atol=1e-9), topic
        assert t[-1] >= seen - 0.1, topic
    assert series['/rov/cmd/thrusters']['t'][-1] >= seen - 0.2     # others' topics too
