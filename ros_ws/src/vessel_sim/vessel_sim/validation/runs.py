"""The validation's scenario runs through the campaign engine: one case per distinct scenario and
overrides, all on one Dask cluster, each kept (bag and summary) for the rows' extractors. A rerun
into the same directory reuses the cases done with the same commit (the engine's rule)."""
import hashlib
import json
import os
import shutil

from ..campaign import engine
from ..campaign.spec import Campaign, parse_assignments
from ..scenario import load_scenario


class Run:
    """One finished case: its status, summary metrics and (lazily) its bag's series."""

    def __init__(self, scenario, sets, row):
        self.scenario, self.sets = scenario, tuple(sets)
        self.status = row.get('status', 'failed')
        self.wall_s = row.get('wall_s')
        self.log_tail = row.get('log_tail')
        self.run_dir = row.get('run_dir')
        self.summary, self._series = {}, None
        path = os.path.join(self.run_dir or '', 'summary.json')
        if self.status == 'ok' and os.path.isfile(path):
            with open(path) as f:
                self.summary = json.load(f)
        elif self.status == 'ok':
            self.status = 'failed'
        self.metrics = self.summary.get('metrics') or {}

    def series(self, topic):
        """{'t', field: array} of a topic of the run's (single) vessel, e.g. 'actuators'; the
        bag is read once, every topic as columns."""
        if self._series is None:
            from ..bag.series import read_series
            self._series = read_series(os.path.join(self.run_dir, 'bag'))
        name = next(iter(self.summary.get('vessels') or {'': None}))
        return self._series[f'/{name}/{topic}']

    def plots(self):
        return [os.path.join(self.run_dir, p) for p in self.summary.get('plots') or []]

    def record(self):
        return {'scenario': self.scenario, 'set': list(self.sets), 'status': self.status,
                'wall_s': self.wall_s, 'run_dir': self.run_dir,
                'log_tail': None if self.status == 'ok' else self.log_tail}


def case_dir(out_dir, scenario, sets):
    label = os.path.splitext(os.path.basename(scenario))[0]
    if sets:
        label += '-' + hashlib.sha1(' '.join(sets).encode()).hexdigest()[:8]
    return os.path.join(out_dir, 'runs', label)


def campaign_for(scenario, sets, library, timeout):
    """A one-case campaign of the scenario with its own seed and the row's overrides."""
    seed = int(load_scenario(scenario, list(sets)).get('seed', 0))
    return Campaign(scenario=scenario, seeds=[seed], sets=parse_assignments(sets, '--set'),
                    library=library, case_timeout=timeout, keep_bags=True)


def _duration(scenario, sets):
    try:
        return float(load_scenario(scenario, list(sets))['duration'])
    except (ValueError, OSError):
        return 0.0


def run_all(keys, out_dir, root, library=False, workers=None, timeout=0.0, progress=None):
    """{(scenario, sets): Run} for every key, the longest scenarios first, all submitted through
    one client of one cluster."""
    keys = sorted(keys, key=lambda k: -_duration(*k))
    runs, campaigns = {}, []
    for scenario, sets in keys:
        directory = case_dir(out_dir, scenario, sets)
        _forget_without_bag(directory)
        try:
            campaigns.append(((scenario, sets),
                              (campaign_for(scenario, sets, library, timeout), directory)))
        except (ValueError, OSError) as e:      # a scenario that does not load: no case
            runs[scenario, sets] = Run(scenario, sets, {'status': 'failed',
                                                         'log_tail': f'{type(e).__name__}: {e}'})
    failed = len(runs)
    rows = engine.run_many([c for _, c in campaigns], root, workers,
                           progress=(lambda done, total, *sim:
                                     progress(failed + done, len(keys), *sim))
                           if progress else None)
    for ((scenario, sets), _), found in zip(campaigns, rows):
        runs[scenario, sets] = Run(scenario, sets, found[0])
    return runs


def _forget_without_bag(directory):
    """A case kept from an earlier validation whose bag was dropped runs again (extractors read
    the bag)."""
    cases = os.path.join(directory, 'cases')
    for name in os.listdir(cases) if os.path.isdir(cases) else []:
        with open(os.path.join(cases, name)) as f:
            run_dir = json.load(f).get('run_dir')
        if not run_dir or not os.path.isdir(os.path.join(run_dir, 'bag')):
            os.remove(os.path.join(cases, name))


def drop_bags(runs):
    """Remove the kept runs' bags (the summaries, logs and plots stay)."""
    for run in runs.values():
        if run.run_dir:
            shutil.rmtree(os.path.join(run.run_dir, 'bag'), ignore_errors=True)
