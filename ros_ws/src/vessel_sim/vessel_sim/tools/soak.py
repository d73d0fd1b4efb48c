"""scripts/soak_determinism: same-seed lockstep runs on a machine kept busy, compared message
for message (a soak test, not part of scripts/test: it takes a while).

    scripts/soak_determinism [-n 10] [--only rov,submarine,ship,hydrofoil] [--out DIR]

For each vessel's reference scenario, one busy loop per core runs while the scenario is run n
times with the same seed; every run's recording must equal the first one's on every topic
(bag/payloads.py). Prints a line per run and exits 1 on any difference.
"""
import argparse
import multiprocessing
import os
import subprocess
import sys
import tempfile

from .. import registry
from ..bag.payloads import differences, payloads



def _burn():
    while True:
        pass


def main(argv=None):
    ap = argparse.ArgumentParser(prog='scripts/soak_determinism',
                                 description=__doc__.split('\n')[0])
    ap.add_argument('-n', type=int, default=10, help='runs per scenario')
    ap.add_argument('--only', default=','.join(registry.names()),
                    help='comma-separated vessels')
    ap.add_argument('--out', default=None, help='where the runs go (default: a temp dir)')
    a = ap.parse_args(argv)
    out = a.out or tempfile.mkdtemp(prefix='soak-')
    root = os.environ.get('VESSEL_ROOT', os.getcwd())
    burners = [multiprocessing.Process(target=_burn, daemon=True)
               for _ in range(os.cpu_count() or 1)]
    for b in burners:
        b.start()
    bad = 0
    try:
        for vessel in a.only.split(','):
            ref = registry.vessel(vessel, '--only').reference     # its bench run
            scenario, duration = ref.scenario, ref.bench
            first = None
            for i in range(a.n):
                run = os.path.join(out, f'{vessel}-{i}')
                proc = subprocess.run([os.path.join(root, 'scripts', 'run'), scenario,
                                       '--out', run, '--set', f'duration={duration}',
                                       '--set', 'seed=1'], capture_output=True, text=True)
                if proc.returncode != 0:
                    print(f'{scenario} run {i}: FAILED ({proc.stderr.strip()[-300:]})')
                    bad += 1
                    continue
                got = payloads(os.path.join(run, 'bag'))
                if first is None:
                    first = got
                    print(f'{scenario} run {i}: reference, {sum(map(len, got.values()))} '
                          f'messages on {len(got)} topics')
                    continue
                diff = differences(first, got)
                bad += bool(diff)
                print(f'{scenario} run {i}: ' + ('identical' if not diff else f'DIFFERS {diff}'))
    finally:
        for b in burners:
            b.terminate()
    print(f'soak: {bad} run(s) failed or differed, {os.cpu_count()} busy loops; runs in {out}')
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main())
