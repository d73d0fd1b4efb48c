"""One campaign case, its measures as a row. A library case runs in the worker's own process
(tools/run.py run_library: no bag unless kept, no plots then either, its timeout checked inside
the loop); a graph case is `scripts/run SCENARIO --set ...` in a process group of its own
(guard.py), with a ROS domain no other case on this host uses. A case that takes its worker
down is given to another worker by the scheduler (engine.py)."""
import contextlib
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import traceback

from ..domains import ros_domain

DOMAINS = range(100, 200)       # clear of the tests' 20..99 and of the default 0
TAIL = 2000                     # characters of a failed case's log kept in its row


def flatten_metrics(summary):
    """{column: scalar} of a summary.json: each vessel's scalar measures (`name.measure` when
    the world has several vessels)."""
    vessels = summary.get('vessels') or {}
    out = {}
    for name, entry in vessels.items():
        for key, value in (entry.get('metrics') or {}).items():
            if value is None or isinstance(value, (bool, int, float)):
                out[f'{name}.{key}' if len(vessels) > 1 else key] = value
    return out


def run_case(job):
    """Run one case (a dict made by engine.py); returns its row (dict)."""
    shutil.rmtree(job['run_dir'], ignore_errors=True)
    os.makedirs(os.path.dirname(job['run_dir']), exist_ok=True)
    return (_in_process if job['library'] else _guarded)(job)


def _row(job):
    return {'case': job['case'], 'seed': job['seed'], **job['parameters'],
            'commit': job['commit'], 'host': socket.gethostname()}


def _in_process(job):
    from ..runtime.library import CaseTimeout
    from ..scenario import load_scenario
    from ..tools.run import run_library, summarise
    run_dir, keep = job['run_dir'], job['keep_bags']
    os.makedirs(os.path.join(run_dir, 'logs'), exist_ok=True)
    log_path = os.path.join(run_dir, 'logs', 'case.log')
    row = _row(job)
    t0 = time.monotonic()
    with open(log_path, 'w') as log:        # the pid: a case that kills its worker is traced
        log.write(f"case {job['case']} in process {os.getpid()} on {row['host']}\n")
    try:
        world = load_scenario(job['scenario'], job['sets'])
        deadline = t0 + job['timeout'] if job['timeout'] else None
        series, wall = run_library(world, run_dir, bag=keep, deadline=deadline,
                                   show_progress=False)
        summary = summarise(world, series, run_dir, wall, plots=keep)
        row['status'] = 'ok'
        row.update(flatten_metrics(summary))
    except CaseTimeout:
        row['status'] = 'timeout'
    except Exception:                       # the case's own failure, with its traceback
        row['status'] = 'failed'
        with open(log_path, 'a') as log:
            log.write(traceback.format_exc())
        row['log_tail'] = case_log(run_dir)
    row['wall_s'] = round(time.monotonic() - t0, 3)
    _keep_or_remove(job, row, run_dir, [])
    return row


def case_log(run_dir):
    """The tail of a library case's logs (its own, then the loop's), '' if none."""
    parts = []
    for name in ('case.log', 'library.log'):
        path = os.path.join(run_dir, 'logs', name)
        if os.path.isfile(path):
            with open(path) as f:
                parts.append(f.read())
    return '\n'.join(parts)[-TAIL:]


def _keep_or_remove(job, row, run_dir, extra):
    if job['keep_bags']:
        row['run_dir'] = run_dir
    else:
        shutil.rmtree(run_dir, ignore_errors=True)
        for path in extra:
            os.remove(path)


def _guarded(job):
    root, run_dir = job['root'], job['run_dir']
    cmd = [os.path.join(root, 'scripts', 'run'), job['scenario'], '--out', run_dir]
    for s in job['sets']:
        cmd += ['--set', s]
    row = _row(job)
    t0 = time.monotonic()
    with ros_domain(DOMAINS) as domain:
        env = dict(os.environ, ROS_DOMAIN_ID=str(domain),
                   ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
        log_path = run_dir + '.log'
        with open(log_path, 'w') as log:
            proc = subprocess.Popen([sys.executable, '-m', 'vessel_sim.campaign.guard',
                                     str(os.getpid()), *cmd], env=env, stdout=log,
                                    stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                    start_new_session=True)
            status = _wait(proc, job['timeout'])
    row['wall_s'] = round(time.monotonic() - t0, 3)
    row['status'] = status
    summary_path = os.path.join(run_dir, 'summary.json')
    if status == 'ok' and os.path.isfile(summary_path):
        with open(summary_path) as f:
            row.update(flatten_metrics(json.load(f)))
    else:
        if status == 'ok':
            row['status'] = 'failed'
        with open(log_path) as f:
            row['log_tail'] = f.read()[-TAIL:]
    _keep_or_remove(job, row, run_dir, [log_path])
    return row


def _wait(proc, timeout):
    try:
        code = proc.wait(timeout=timeout or None)
    except subprocess.TimeoutExpired:
        _stop_group(proc)
        return 'timeout'
    return 'ok' if code == 0 else 'failed'


def _stop_group(proc):
    """SIGINT to the case's group (a clean stop), SIGKILL after 10 s."""
    with contextlib.suppress(ProcessLookupError):
        os.killpg(proc.pid, signal.SIGINT)
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
