"""scripts/plot BAG: PNG time histories of every topic of any bag, with units (no ROS).

    scripts/plot BAG [--out DIR] [--topics /rov/state ...] [--fields REGEX]

One figure per topic (several when it has many fields), one panel per numeric field against
sim time; covariance matrices and header stamps are left out. Units come from the message
definitions in the bag (bag/field_units.py). Default output: BAG/../plots (or BAG_plots for a
file). Prints the PNG paths, the directory last.
"""
import argparse
import os
import re
import sys

from ..bag.field_units import field_units, unit_of
from ..bag.reader import Bag, BagReadError
from ..bag.series import read_series
from ..plots.figure import subplots

LEFT_OUT = re.compile(r'(^header\.|covariance|(^|\.)(sec|nanosec)$)')
PER_FIGURE = 12


def default_out(bag_path):
    bag_path = os.path.abspath(bag_path.rstrip('/'))
    if os.path.isdir(bag_path):
        return os.path.join(os.path.dirname(bag_path), 'plots')
    return os.path.splitext(bag_path)[0] + '_plots'


def plot_bag(bag_path, out_dir, topics=None, fields=None):
    bag = Bag(bag_path)
    series = read_series(bag, topics)
    os.makedirs(out_dir, exist_ok=True)
    paths = []
    for topic in sorted(series):
        s = series[topic]
        info = bag.topics[topic]
        units = field_units(info.definition, info.type)
        names = [k for k in s if k != 't' and not LEFT_OUT.search(k)
                 and (fields is None or fields.search(k))]
        if not names or len(s['t']) == 0:
            continue
        groups = [names[i:i + PER_FIGURE] for i in range(0, len(names), PER_FIGURE)]
        for g, group in enumerate(groups):
            fig, axes = subplots(len(group), 1, figsize=(8, 1.6 + 1.4 * len(group)),
                                 sharex=True, squeeze=False)
            for ax, name in zip(axes[:, 0], group):
                ax.plot(s['t'], s[name], lw=0.8)
                unit = unit_of(units, name)
                ax.set_ylabel(f'{name}\n[{unit}]' if unit else name, fontsize=7)
                ax.grid(True, lw=0.3)
            axes[-1, 0].set_xlabel('sim time [s]')
            suffix = f' ({g + 1}/{len(groups)})' if len(groups) > 1 else ''
            fig.suptitle(f'{topic}  {info.type}{suffix}', fontsize=9)
            fig.tight_layout()
            name = topic.strip('/').replace('/', '_') or 'root'
            path = os.path.join(out_dir, f'{name}{"_" + str(g + 1) if len(groups) > 1 else ""}'
                                         '.png')
            fig.savefig(path, dpi=90)
            paths.append(path)
    return paths, bag.problems


def main(argv=None):
    ap = argparse.ArgumentParser(prog='scripts/plot', description=__doc__.split('\n')[0])
    ap.add_argument('bag')
    ap.add_argument('--out', default=None)
    ap.add_argument('--topics', nargs='+', default=None)
    ap.add_argument('--fields', default=None, help='plot only fields matching this regex')
    a = ap.parse_args(argv)
    out = a.out or default_out(a.bag)
    try:
        paths, problems = plot_bag(a.bag, out, a.topics,
                                   re.compile(a.fields) if a.fields else None)
    except (BagReadError, re.error, OSError) as err:
        print(f'plot: {err}', file=sys.stderr)
        return 1
    for problem in problems:
        print(f'plot: {problem}', file=sys.stderr)
    for p in paths:
        print(p)
    print(out)
    return 0


if __name__ == '__main__':
    sys.exit(main())
