"""scripts/compare BAG_A BAG_B: per-topic, per-field differences of two bags (no ROS).

    scripts/compare BAG_A BAG_B [--topics /rov/state ...] [--fields REGEX] [--tolerance 1e-9]
        [--json FILE]

Samples are paired by time stamp (exactly equal stamps, as two lockstep runs give); when the
two time bases differ, B is interpolated linearly onto A's times within their overlap. For each
numeric field: max |B - A|, RMS, and the first time |B - A| exceeds the tolerance. Angles that
wrap (heading, course) are differenced on the circle. Exit code 1 when any field differs by
more than --tolerance or a topic given with --topics is missing from a bag; 0 otherwise.
"""
import argparse
import json
import math
import re
import sys

import numpy as np

from ..bag.reader import BagReadError
from ..bag.series import read_series

WRAPPED = re.compile(r'(^|\.)(heading|course_over_ground)$')
SKIPPED = re.compile(r'^header\.stamp\.')


def pair(ta, tb):
    """Index arrays (ia, ib) of equal stamps (to the nanosecond), or None if too few match."""
    na, nb = np.round(ta * 1e9).astype(np.int64), np.round(tb * 1e9).astype(np.int64)
    common, ia, ib = np.intersect1d(na, nb, return_indices=True)
    if len(common) >= 0.9 * min(len(na), len(nb)):
        return ia, ib
    return None


def field_diff(name, a, b):
    d = b - a
    if WRAPPED.search(name):
        d = (d + math.pi) % (2 * math.pi) - math.pi
    return d


def compare_topic(sa, sb, tolerance, fields=None):
    """{field: {'max', 'rms', 'first_divergence', 'samples'}} for the fields both topics have."""
    ta, tb = sa['t'], sb['t']
    paired = pair(ta, tb)
    if paired is not None:
        ia, ib = paired
        t = ta[ia]
    else:
        lo, hi = max(ta[0], tb[0]), min(ta[-1], tb[-1])
        ia = np.nonzero((ta >= lo) & (ta <= hi))[0]
        t = ta[ia]
        ib = None
    out = {}
    for name in sa:
        if name == 't' or name not in sb or SKIPPED.match(name):
            continue
        if fields is not None and not fields.search(name):
            continue
        a = sa[name][ia]
        b = sb[name][ib] if ib is not None else np.interp(t, tb, sb[name])
        d = np.abs(field_diff(name, a, b))
        both_nan = np.isnan(a) & np.isnan(b)
        d = np.where(both_nan, 0.0, d)
        d = np.where(np.isnan(d), np.inf, d)        # present in one run only
        if len(d) == 0:
            continue
        over = np.nonzero(d > tolerance)[0]
        out[name] = {'max': float(d.max()), 'rms': float(np.sqrt(np.mean(d ** 2))),
                     'first_divergence': float(t[over[0]]) if len(over) else None,
                     'samples': int(len(d))}
    return out


def compare_bags(a, b, topics=None, fields=None, tolerance=1e-9):
    sa, sb = read_series(a, topics), read_series(b, topics)
    wanted = topics or sorted(set(sa) | set(sb))
    report = {'topics': {}, 'only_in_a': [], 'only_in_b': [], 'missing': []}
    for topic in wanted:
        if topic not in sa or topic not in sb:
            if topics:
                report['missing'].append(topic)
            if topic in sa:
                report['only_in_a'].append(topic)
            elif topic in sb:
                report['only_in_b'].append(topic)
            continue
        report['topics'][topic] = {
            'samples_a': len(sa[topic]['t']), 'samples_b': len(sb[topic]['t']),
            'fields': compare_topic(sa[topic], sb[topic], tolerance, fields)}
    return report


def exceeded(report, tolerance):
    bad = [(topic, name, r) for topic, info in report['topics'].items()
           for name, r in info['fields'].items() if r['max'] > tolerance]
    return bad


def print_report(report, tolerance, out=None, verbose=False):
    """Fields beyond the tolerance (all fields with verbose), one line each, per topic."""
    out = out or sys.stdout
    for topic, info in report['topics'].items():
        shown = {n: r for n, r in info['fields'].items() if verbose or r['max'] > tolerance}
        equal = len(info['fields']) - sum(1 for r in info['fields'].values()
                                          if r['max'] > tolerance)
        print(f"{topic}  ({info['samples_a']} / {info['samples_b']} samples, "
              f"{equal}/{len(info['fields'])} fields within {tolerance:g})", file=out)
        for name, r in shown.items():
            flag = ' ' if r['max'] <= tolerance else '*'
            first = '-' if r['first_divergence'] is None else f"{r['first_divergence']:.3f} s"
            print(f"  {flag} {name:40s} max {r['max']:.3e}  rms {r['rms']:.3e}  "
                  f"first > tol at {first}", file=out)
    for key, label in (('only_in_a', 'only in A'), ('only_in_b', 'only in B'),
                       ('missing', 'missing')):
        if report[key]:
            print(f"{label}: {' '.join(report[key])}", file=out)


def main(argv=None):
    ap = argparse.ArgumentParser(prog='scripts/compare', description=__doc__.split('\n')[0])
    ap.add_argument('bag_a')
    ap.add_argument('bag_b')
    ap.add_argument('--topics', nargs='+', default=None)
    ap.add_argument('--fields', default=None, help='compare only fields matching this regex')
    ap.add_argument('--tolerance', type=float, default=1e-9,
                    help='largest accepted |B - A| of any field (default 1e-9)')
    ap.add_argument('--json', default=None, help='also write the report to this file')
    ap.add_argument('--verbose', action='store_true', help='list equal fields too')
    a = ap.parse_args(argv)
    if not a.tolerance >= 0.0:
        ap.error('--tolerance must be >= 0')
    try:
        report = compare_bags(a.bag_a, a.bag_b, a.topics,
                              re.compile(a.fields) if a.fields else None, a.tolerance)
    except (BagReadError, re.error) as err:
        print(f'compare: {err}', file=sys.stderr)
        return 2
    print_report(report, a.tolerance, verbose=a.verbose)
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(report, f, indent=1)
    bad = exceeded(report, a.tolerance)
    if bad or report['missing']:
        worst = max(bad, key=lambda x: x[2]['max']) if bad else None
        text = f'{len(bad)} fields differ by more than {a.tolerance:g}'
        if worst:
            text += f" (largest: {worst[0]} {worst[1]} {worst[2]['max']:.3e})"
        if report['missing']:
            text += f"; missing topics: {' '.join(report['missing'])}"
        print(text)
        return 1
    print(f'no difference beyond {a.tolerance:g}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
