"""scripts/campaign: Monte Carlo runs and parameter sweeps of a scenario on Dask.

    scripts/campaign SCENARIO --seeds 1-100 [--grid KEY=V1,V2,...] [--random KEY=DIST]
        [--set KEY=VALUE] [--library] [--workers N] [--scheduler ADDRESS] [--case-timeout S]
        [--keep-bags] --out DIR
    scripts/campaign SPEC.yaml [--workers N] [--scheduler ADDRESS] [--out DIR]
    scripts/campaign NAME ...      (a spec of the package's campaigns/, e.g. rov_current_sweep)

KEY is any `scripts/run --set` path. The cases are the product of the seeds and the grid's
values; a random draw (uniform(a,b), normal(mu,sigma), choice(a,b,...)) is seeded from the case.
Writes DIR/results.csv, results.parquet, summary.md, plots/ and cases/ (campaign/report.py).
"""
import argparse
import os
import sys
import time

import yaml

from ..campaign import engine, report
from ..campaign.spec import from_mapping, parse_assignments
from ..parameters import ParameterError
from ..scenario import scenarios_dir


def spec_path(target):
    """A campaign spec file: a path, or the name of one of the package's campaigns/."""
    if target.endswith(('.yaml', '.yml')) and os.path.isfile(target):
        return target
    path = os.path.join(scenarios_dir(), '..', 'campaigns', target + '.yaml')
    return path if os.path.isfile(path) else None


def spec_from_args(a):
    path = spec_path(a.target)
    if path:
        with open(path) as f:
            mapping = yaml.safe_load(f) or {}
        for key in ('seeds', 'grid', 'random', 'set'):
            if getattr(a, key.replace('-', '_')):
                raise ParameterError(f'--{key}', getattr(a, key), 'in the spec file, not both')
        if a.library:
            mapping['library'] = True
        if a.keep_bags:
            mapping['keep_bags'] = True
        if a.case_timeout is not None:
            mapping['case_timeout'] = a.case_timeout
        return from_mapping(mapping), os.path.splitext(os.path.basename(path))[0]
    mapping = {'scenario': a.target, 'seeds': a.seeds or '1',
               'grid': parse_assignments(a.grid, '--grid', split_values=True),
               'random': parse_assignments(a.random, '--random'),
               'set': parse_assignments(a.set, '--set'), 'library': a.library,
               'keep_bags': a.keep_bags, 'case_timeout': a.case_timeout or 0.0}
    return from_mapping(mapping), a.target


def main(argv=None):
    ap = argparse.ArgumentParser(prog='scripts/campaign', description=__doc__.split('\n')[0])
    ap.add_argument('target', help='scenario name or file, or a campaign SPEC.yaml')
    ap.add_argument('--seeds', default=None, help="'1-100', '1,2,5'")
    ap.add_argument('--grid', action='append', default=[], metavar='KEY=V1,V2,...')
    ap.add_argument('--random', action='append', default=[], metavar='KEY=DIST')
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    ap.add_argument('--library', action='store_true', help='run the cases without ROS')
    ap.add_argument('--workers', type=int, default=None, help='local workers (default: cores)')
    ap.add_argument('--scheduler', default=None, help='address of a running Dask scheduler')
    ap.add_argument('--case-timeout', type=float, default=None, help='[s] wall time per case')
    ap.add_argument('--keep-bags', action='store_true', help="keep each case's run directory")
    ap.add_argument('--out', default=None, help='results directory (default campaigns/NAME)')
    a = ap.parse_args(argv)
    try:
        campaign, name = spec_from_args(a)
        cases = campaign.cases()
    except (ParameterError, FileNotFoundError, ValueError) as e:
        print(f'scripts/campaign: {e}', file=sys.stderr)
        return 2
    root = os.environ.get('VESSEL_ROOT', os.getcwd())
    out = os.path.abspath(a.out or os.path.join('campaigns', name))
    os.makedirs(out, exist_ok=True)
    kind = 'library' if campaign.library else 'graph'
    print(f'{len(cases)} cases of {campaign.scenario} ({kind}) -> {out}', file=sys.stderr)
    t0 = time.monotonic()
    rows = engine.run(campaign, out, root, workers=a.workers, scheduler=a.scheduler,
                      progress=engine.terminal_progress())
    df = report.write(rows, campaign.parameter_keys, out,
                      campaign.description or f'Campaign {name}: {campaign.scenario}')
    wall = time.monotonic() - t0
    ok = int((df['status'] == 'ok').sum())
    print(f'{ok}/{len(df)} cases ok in {wall:.1f} s wall; {out}/summary.md')
    print(out)
    return 0


if __name__ == '__main__':
    sys.exit(main())
