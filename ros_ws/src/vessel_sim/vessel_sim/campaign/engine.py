"""Running a campaign's cases on Dask: a LocalCluster of this machine's cores by default, or a
running cluster (`--scheduler ADDRESS`). Each case is one task (runner.run_case); a task whose
worker dies is given to another worker by the scheduler, and a case that crashes or times out
still gives a row. Finished cases are kept in DIR/cases/<key>.json, so a rerun with the same
commit and the same resolved scenario skips them."""
import hashlib
import json
import os
import subprocess
import sys
import time

import yaml

from ..scenario import load_scenario, to_file
from .runner import case_log, run_case


def git_commit(root):
    try:
        return subprocess.run(['git', '-C', root, 'describe', '--always', '--dirty'],
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return 'unknown'


def scenario_hash(campaign, case):
    world = to_file(load_scenario(campaign.scenario, case.sets))
    return hashlib.sha1(yaml.safe_dump(world, sort_keys=True).encode()).hexdigest()[:12]


def jobs(campaign, out_dir, root, commit):
    """The cases still to run: (job dict, previous row or None) for each."""
    out = []
    for case in campaign.cases():
        key = case.key(campaign.scenario, campaign.library)
        resolved = scenario_hash(campaign, case)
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
                     'scenario_hash': resolved,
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
    """Every case's row (previous ones reused); `progress(done, total)` after each case."""
    return run_many([(campaign, out_dir)], root, workers, scheduler, progress)[0]


def run_many(campaigns, root, workers=None, scheduler=None, progress=None):
    """The rows of several campaigns [(campaign, out_dir)] run on one cluster through one client,
    their cases submitted in that order: a list of row lists, one per campaign."""
    from dask.distributed import as_completed
    commit = git_commit(root)
    results, pending = [], []
    for i, (campaign, out_dir) in enumerate(campaigns):
        os.makedirs(os.path.join(out_dir, 'cases'), exist_ok=True)
        todo = jobs(campaign, out_dir, root, commit)
        results.append([prev for _, prev in todo if prev is not None])
        pending += [(i, out_dir, job) for job, prev in todo if prev is None]
    total = sum(map(len, results)) + len(pending)
    done = total - len(pending)
    if progress:
        progress(done, total)
    if not pending:
        return results
    client = client_for(workers, scheduler)
    try:
        futures = {client.submit(run_case, job, key=f"case-{job['case']}-{time.time_ns()}",
                                 pure=False): (i, out_dir, job) for i, out_dir, job in pending}
        for future in as_completed(futures):
            i, out_dir, job = futures[future]
            try:
                row = future.result()
            except Exception as e:           # the task itself failed (its workers died...)
                row = {'case': job['case'], 'seed': job['seed'], **job['parameters'],
                       'commit': commit, 'status': 'failed', 'wall_s': None,
                       'log_tail': f'{type(e).__name__}: {e}\n{case_log(job["run_dir"])}'}
            row['scenario_hash'] = job['scenario_hash']
            with open(os.path.join(out_dir, 'cases', f"{job['case']}.json"), 'w') as f:
                json.dump(row, f, indent=1, sort_keys=True, allow_nan=True)
            results[i].append(row)
            done += 1
            if progress:
                progress(done, total)
    finally:
        client.close()
        cluster = getattr(client, 'cluster', None)
        if cluster is not None:
            cluster.close()
    return results


def terminal_progress(total_label='cases'):
    """A tqdm bar on a terminal, a line a minute otherwise."""
    state = {'bar': None, 'last': 0.0}

    def update(done, total):
        if sys.stderr.isatty():
            from tqdm import tqdm
            if state['bar'] is None:
                state['bar'] = tqdm(total=total, unit=total_label[:-1])
            state['bar'].n = done
            state['bar'].refresh()
            if done >= total:
                state['bar'].close()
        elif time.monotonic() - state['last'] >= 60.0 or done >= total:
            state['last'] = time.monotonic()
            print(f'campaign: {done}/{total} {total_label}', file=sys.stderr, flush=True)
    return update
