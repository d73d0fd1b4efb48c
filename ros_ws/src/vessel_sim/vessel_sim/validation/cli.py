"""scripts/validate: measure the four sources' statements on the reproduction scenarios.

    scripts/validate [--only PATTERN] [--library] [--strict] [--out DIR] [--workers N]
        [--case-timeout S] [--keep-bags]

Runs every scenario the selected rows need through the campaign engine (graph cases, or library
cases with --library; one case per distinct scenario and overrides, in parallel), evaluates the
rows (ros_ws/src/vessel_sim/validation/*.yaml) and writes DIR/validation.json, report.md,
report.html and plots/. PATTERN is a glob on the row ids and scenario names (a plain word
matches as a substring; the siblings of the rows it selects come with them). Exit code 0 when
every row ran and every fail or lost row has its cause; 1 when a run crashed, a row could not be
measured or a row's cause is open, and with --strict also on any failed row; 2 on bad arguments.
"""
import argparse
import datetime
import os
import sys
import time

from ..campaign.engine import git_commit, terminal_progress
from ..parameters import ParameterError
from . import report, runs as runs_mod
from .judge import evaluate, settle
from .statements import load_rows, runs_needed, selected, vessels


def main(argv=None):
    ap = argparse.ArgumentParser(prog='scripts/validate', description=__doc__.split('\n')[0])
    ap.add_argument('--only', default=None, metavar='PATTERN',
                    help='rows whose id or scenario matches (glob; a word: substring)')
    ap.add_argument('--library', action='store_true', help='library runs (no ROS), faster')
    ap.add_argument('--strict', action='store_true', help='exit 1 on any failed row too')
    ap.add_argument('--out', default=os.path.join('runs', 'validation'),
                    help='output directory (default runs/validation)')
    ap.add_argument('--workers', type=int, default=None, help='local workers (default: cores)')
    ap.add_argument('--case-timeout', type=float, default=0.0, help='[s] wall time per run')
    ap.add_argument('--keep-bags', action='store_true', help="keep the runs' bags")
    a = ap.parse_args(argv)
    t0 = time.monotonic()
    try:
        rows = selected(load_rows(), a.only)
    except (ParameterError, OSError) as e:
        print(f'scripts/validate: {e}', file=sys.stderr)
        return 2
    if not rows:
        print(f'scripts/validate: no row matches --only {a.only!r}', file=sys.stderr)
        return 2
    root = os.environ.get('VESSEL_ROOT', os.getcwd())
    out = os.path.abspath(a.out)
    os.makedirs(os.path.join(out, 'plots'), exist_ok=True)
    keys = runs_needed(rows)
    print(f'{len(rows)} rows, {len(keys)} runs ({"library" if a.library else "graph"}) -> {out}',
          file=sys.stderr)
    runs = runs_mod.run_all(keys, out, root, library=a.library, workers=a.workers,
                            timeout=a.case_timeout, progress=terminal_progress('runs'))
    results = settle([evaluate(r, runs) for r in rows])
    doc = {'version': git_commit(root),
           'date': datetime.datetime.now().isoformat(timespec='seconds'),
           'mode': 'library' if a.library else 'graph', 'only': a.only, 'strict': a.strict,
           'runs': [runs[k].record() for k in keys], 'rows': results,
           'counts': report.counts(results),
           'vessels': {v: report.counts([r for r in results if r['vessel'] == v])
                       for v in vessels()},
           'plots': {}, 'docs_root': os.path.relpath(root, out)}
    for vessel in doc['vessels']:
        path = report.deviation_plot([r for r in results if r['vessel'] == vessel], vessel,
                                     os.path.join(out, 'plots', f'{vessel}_deviation.png'))
        if path:
            doc['plots'][vessel] = os.path.relpath(path, out)
    doc['histories'] = report.copy_histories(runs, {r['scenario']: r['vessel'] for r in rows
                                                   if r.get('scenario')}, out)
    if not a.keep_bags:
        runs_mod.drop_bags(runs)
    doc['wall_time_s'] = round(time.monotonic() - t0, 1)
    report.write(doc, out)
    c = doc['counts']
    print(f"{report.verdict_line(c)}; {len(keys)} runs in {doc['wall_time_s']:.0f} s wall; "
          f"version {doc['version']}")
    for r in results:
        if r['cause'] and r['cause']['kind'] == 'open':
            print(f"open: {r['id']} ({r['status']}): {r['cause'].get('evidence', '')}",
                  file=sys.stderr)
    print(out)
    return exit_code(c, any(r.status != 'ok' for r in runs.values()), a.strict)


def exit_code(counts, crashed, strict):
    """1 when a run crashed, a row could not be measured or a cause is open (and with strict
    on any failed row), else 0."""
    return 1 if crashed or counts['error'] or counts['open'] or (strict and counts['fail']) \
        else 0


if __name__ == '__main__':
    sys.exit(main())
