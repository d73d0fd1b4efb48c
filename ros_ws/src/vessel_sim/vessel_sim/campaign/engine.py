"""Running a campaign's cases on Dask: a LocalCluster of this machine's cores by default, or a
running cluster (`--scheduler ADDRESS`). Each case is one task (runner.run_case); a task whose
worker dies is given to another worker by the scheduler, and a case that crashes or times out
still gives a row. Finished cases are kept in DIR/cases/<key>.json, so a rerun with the same
commit and the same resolved scenario skips them. While they run, the client reads each case's
simulated time from its run's logs/sim_time (tools/progress.py) for the progress line."""
import contextlib
import hashlib
import json
import os
import subprocess
import sys
import time

import yaml

from ..scenario import load_scenario, to_file
from ..tools.progress import read_sim_time, sim_time_path
from .runner import case_log, run_case

POLL = 0.5          # [s] between looks at the running cases (their simulated time)


def git_commit(root):
    try:
        return subprocess.run(['git', '-C', root, 'describe', '--always', '--dirty'],
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return 'unknown'


def scenario_hash(world):
    return hashlib.sha1(yaml.safe_dump(to_file(world), sort_keys=True).encode()).hexdigest()[:12]


def jobs(campaign, out_dir, root, commit):
    """Every case: (job dict, previous row or None when it is still to run)."""
    out = []
    for case in campaign.cases():
        key = case.key(campaign.scenario, campaign.library)
        world = load_scenario(campaign.scenario, case.sets)
        resolved = scenario_hash(world)
        path = os.path.join(out_dir, 'cases', f'{key}.json')
        previous = None
        if os.path.isfile(path):
            with open(path) as f:
                previous = json.load(f)
            if previous.get('status') != 'ok' or previous.get('commit') != commit or \
                    previous.get('scenario_hash') != resolved:
                previous = None
        out.append(({'case': key, 'seed': case.seed, 'parameters': case.parameters,
                     'sets': case.sets, 'scenario': campaign.scenario, 'root': root,
                     'library': campaign.library, 'timeout': campaign.case_timeout,
                     'keep_bags': campaign.keep_bags, 'commit': commit,
                     'scenario_hash': resolved, 'duration': float(world['duration']),
                     'run_dir': os.path.join(out_dir, 'runs', key)}, previous))
    return out


def client_for(workers=None, scheduler=None):
    from dask.distributed import Client, LocalCluster
    if scheduler:
        return Client(scheduler)
    cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                           processes=True, dashboard_address=None)
    return Client(cluster)


def run(campaign, out_dir, root, workers=None, scheduler=None, progress=None):
    """Every case's row (previous ones reused); `progress` as for run_many."""
    return run_many([(campaign, out_dir)], root, workers, scheduler, progress)[0]


class SimulatedTime:
    """Simulated time done over planned: a finished case (or one reused) counts its whole
    duration, a running one the most its run's logs/sim_time has said (a case that ends
    removes its run directory before the client hears that it ended)."""

    def __init__(self):
        self.planned = self.finished = 0.0
        self.duration, self.seen = {}, {}      # of the running cases, by run dir

    def add(self, job, done):
        self.planned += job['duration']
        if done:
            self.finished += job['duration']
        else:
            self.duration[job['run_dir']] = job['duration']
            self.seen[job['run_dir']] = 0.0

    def finish(self, job):
        self.finished += self.duration.pop(job['run_dir'])
        del self.seen[job['run_dir']]

    def done(self):
        for d, duration in self.duration.items():
            self.seen[d] = min(max(self.seen[d], read_sim_time(sim_time_path(d))), duration)
        return self.finished + sum(self.seen.values())


def run_many(campaigns, root, workers=None, scheduler=None, progress=None):
    """The rows of several campaigns [(campaign, out_dir)] run on one cluster through one client,
    their cases submitted in that order: a list of row lists, one per campaign.
    `progress(cases done, cases, simulated s done, simulated s planned)`: at the start, after
    each case, and every POLL s while they run."""
    from dask.distributed import as_completed
    commit = git_commit(root)
    results, pending, sim = [], [], SimulatedTime()
    for i, (campaign, out_dir) in enumerate(campaigns):
        os.makedirs(os.path.join(out_dir, 'cases'), exist_ok=True)
        todo = jobs(campaign, out_dir, root, commit)
        results.append([prev for _, prev in todo if prev is not None])
        pending += [(i, out_dir, job) for job, prev in todo if prev is None]
        for job, prev in todo:
            sim.add(job, prev is not None)
    total = sum(map(len, results)) + len(pending)
    done = total - len(pending)

    def report():
        if progress:
            progress(done, total, sim.done(), sim.planned)
    report()
    if not pending:
        return results
    for _, _, job in pending:           # an earlier, interrupted run's time is not this one's
        with contextlib.suppress(FileNotFoundError):
            os.remove(sim_time_path(job['run_dir']))
    client = client_for(workers, scheduler)
    try:
        futures = {client.submit(run_case, job, key=f"case-{job['case']}-{time.time_ns()}",
                                 pure=False): (i, out_dir, job) for i, out_dir, job in pending}
        finished = as_completed(futures)
        while not finished.is_empty():
            batch = finished.next_batch(block=False)
            if not batch:
                time.sleep(POLL)
            for future in batch:
                i, out_dir, job = futures[future]
                results[i].append(_row(future, job, out_dir, commit))
                sim.finish(job)
                done += 1
            report()
    finally:
        client.close()
        cluster = getattr(client, 'cluster', None)
        if cluster is not None:
            cluster.close()
    return results


def _row(future, job, out_dir, commit):
    """A finished case's row, kept in out_dir/cases/."""
    try:
        row = future.result()
    except Exception as e:           # the task itself failed (its workers died...)
        row = {'case': job['case'], 'seed': job['seed'], **job['parameters'],
               'commit': commit, 'status': 'failed', 'wall_s': None,
               'log_tail': f'{type(e).__name__}: {e}\n{case_log(job["run_dir"])}'}
    row['scenario_hash'] = job['scenario_hash']
    with open(os.path.join(out_dir, 'cases', f"{job['case']}.json"), 'w') as f:
        json.dump(row, f, indent=1, sort_keys=True, allow_nan=True)
    return row


def terminal_progress(total_label='cases'):
    """The cases done and the simulated time done over planned: a tqdm bar of simulated
    seconds on a terminal, a line a minute otherwise."""
    state = {'bar': None, 'last': -float('inf')}

    def update(done, total, sim_done, sim_planned):
        text = f'{done}/{total} {total_label}'
        if sys.stderr.isatty():
            from tqdm import tqdm
            if state['bar'] is None:
                state['bar'] = tqdm(total=round(sim_planned), desc=text,
                                    bar_format='{desc}, {n:,.0f}/{total:,.0f} s simulated '
                                    '|{bar}| {percentage:3.0f}% [{elapsed}<{remaining}]')
            state['bar'].n = round(sim_done)
            state['bar'].set_description_str(text, refresh=True)
            if done >= total:
                state['bar'].close()
        elif time.monotonic() - state['last'] >= 60.0 or done >= total:
            state['last'] = time.monotonic()
            share = 100.0 * sim_done / sim_planned if sim_planned else 100.0
            print(f'campaign: {text}, {sim_done:,.0f}/{sim_planned:,.0f} s simulated '
                  f'({share:.0f} %)', file=sys.stderr, flush=True)
    return update
