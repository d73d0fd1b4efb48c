"""scripts/bench sections of the ROS-free loop (printed, never asserted):

- `library`: each vessel's library loop factor (simulated time over the wall time of
  `runtime.library.run`, the bag written, after a warm-up run: no start-up, no summary), beside
  the factor of the same loop at commit BASELINE (a detached worktree of it, run from its
  sources); `scripts/run rov_station_keeping --library` end to end beside the graph run;
  `rov_fleet_10 --library`;
- `memory`: the peak RSS of `scripts/run --library` runs, the longest spiral included, and its
  growth per recorded message;
- `validate`: the wall time of the full `scripts/validate --library`.
"""
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

from .. import registry

BASELINE = '8bcadac'        # the commit before the tick engine (issue 17's "now")
LOOP_SPAN = 2.0            # a loop runs its vessel's reference scenario for twice its bench run
LONGEST = ['ship_spiral_25_12kn', 'ship_spiral_25_8kn']     # beside the reference scenarios

LOOP = r'''
import json, shutil, sys, tempfile, time
from vessel_sim.runtime import library
from vessel_sim.scenario import load_scenario
scenario, duration = sys.argv[1], float(sys.argv[2])
out = {}
for label, d in (('warm-up', 2.0), ('run', duration)):
    world = load_scenario(scenario, [f'duration={d}', 'plots=null', 'metrics=null'])
    tmp = tempfile.mkdtemp()
    t0 = time.perf_counter()
    library.run(world, tmp)
    out[label] = time.perf_counter() - t0
    shutil.rmtree(tmp)
print(json.dumps({'factor': duration / out['run']}))
'''


def _root():
    return os.environ.get('VESSEL_ROOT', os.getcwd())


def baseline_tree():
    """A detached worktree of BASELINE (made once, kept in the temporary directory: its
    compiled kernels stay cached there), or None when git cannot make it."""
    path = os.path.join(tempfile.gettempdir(), f'vessel_sim-bench-{BASELINE}')
    if not os.path.isdir(path):
        made = subprocess.run(['git', '-C', _root(), 'worktree', 'add', '--detach', path,
                               BASELINE], capture_output=True)
        if made.returncode != 0:
            return None
    return path


def loop_factor(scenario, duration, tree=None):
    """The library loop factor of `scenario`, from this tree's sources or from `tree`'s."""
    env = dict(os.environ)
    if tree is not None:
        src = [os.path.join(tree, 'ros_ws', 'src', p) for p in ('vessel_sim', 'vessel_control')]
        env['PYTHONPATH'] = os.pathsep.join(src + [env.get('PYTHONPATH', '')])
    proc = subprocess.run([sys.executable, '-c', LOOP, scenario, str(duration)], env=env,
                          capture_output=True, text=True, timeout=1800)
    if proc.returncode != 0:
        return None
    return json.loads(proc.stdout.strip().splitlines()[-1])['factor']


def _run(args):
    """(wall [s], peak RSS [bytes]) of `scripts/run ARGS` (its own process tree)."""
    t0 = time.monotonic()
    proc = subprocess.Popen([os.path.join(_root(), 'scripts', 'run'), *args],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.monotonic() - t0
    if os.waitstatus_to_exitcode(status) != 0:
        return None, None
    return wall, usage.ru_maxrss * 1024


def library_section(vessels):
    print(f'== library loop (no ROS): simulated / wall time of runtime.library.run, bag '
          f'written; beside it the same loop at {BASELINE}')
    tree = baseline_tree()
    for vessel in vessels:
        ref = registry.vessel(vessel).reference
        scenario, duration = ref.scenario, LOOP_SPAN * ref.bench
        now = loop_factor(scenario, duration)
        then = loop_factor(scenario, duration, tree) if tree else None
        ratio = f', {now / then:.1f}x faster' if now and then else ''
        print(f'{vessel} ({scenario}, {duration:g} s): {_x(now)} (at {BASELINE}: {_x(then)}'
              f'{ratio})')
    with tempfile.TemporaryDirectory() as tmp:
        sets = ['--set', 'duration=60', '--set', 'plots=null']
        lib, _ = _run(['rov_station_keeping', '--library', '--out', f'{tmp}/l', *sets])
        graph, _ = _run(['rov_station_keeping', '--out', f'{tmp}/g', *sets])
        share = f', {lib / graph:.2f} of the graph run ({graph:.1f} s)' if lib and graph else ''
        print(f'scripts/run rov_station_keeping --library, 60 s, plots off, end to end: '
              f'{_s(lib)}{share}')
        wall, _ = _run(['rov_fleet_10', '--library', '--out', f'{tmp}/f', '--set',
                        'duration=60'])
        print(f'rov_fleet_10 --library, 60 s, end to end: {_s(wall)}'
              + (f', real-time factor {60 / wall:.1f}x' if wall else ''))


def memory_section():
    print('== memory: peak RSS of scripts/run SCENARIO --library --set plots=null')
    largest = small = None
    scenarios = [m.reference.scenario for m in registry.vessels().values()] + LONGEST
    with tempfile.TemporaryDirectory() as tmp:
        for scenario in scenarios:
            out = os.path.join(tmp, scenario)
            _, rss = _run([scenario, '--library', '--out', out, '--set', 'plots=null'])
            if rss is None:
                print(f'{scenario}: failed')
                continue
            messages = _messages(os.path.join(out, 'bag'))
            print(f'{scenario}: {rss / 2**20:.0f} MB, {messages} messages recorded')
            if largest is None or rss > largest[1]:
                largest = (scenario, rss, messages)
            if scenario == scenarios[0]:
                small = (rss, messages)
    if largest and small:
        scenario, rss, messages = largest
        growth = (rss - small[0]) / max(1, messages - small[1])
        print(f'largest: {scenario} {rss / 2**20:.0f} MB; {growth:.0f} bytes per recorded '
              f'message beyond {scenarios[0]}')


def _messages(bag):
    import yaml
    with open(os.path.join(bag, 'metadata.yaml')) as f:
        return yaml.safe_load(f)['rosbag2_bagfile_information']['message_count']


def validate_section():
    print('== validation: scripts/validate --library, every row')
    with tempfile.TemporaryDirectory() as tmp:
        t0 = time.monotonic()
        proc = subprocess.run([os.path.join(_root(), 'scripts', 'validate'), '--library',
                               '--out', tmp], stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
        wall = time.monotonic() - t0
        peak = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss * 1024
    print(f'full library validation: {wall:.0f} s wall (exit code {proc.returncode}), '
          f'largest process {peak / 2**20:.0f} MB')


def _x(value):
    return f'{value:.0f}x' if value else 'n/a'


def _s(value):
    return f'{value:.1f} s' if value else 'failed'
