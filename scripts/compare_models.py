"""scripts/compare_models: the vessel models of this tree against those of an earlier revision.

    scripts/compare_models [--rev 071fbfe] [--only PATTERN] [--samples N]

A verification tool that prints figures (never a pass/fail test). The revision's
`ros_ws/src/vessel_sim` is extracted with `git archive` into a temporary directory; each side runs
in its own worker process with its own `vessel_sim` first on sys.path and its own parameter files.

1. Derivatives: N random states and commands (within the command fields' ranges) per case, cases
   covering currents, wind and waves. Figures: `derivatives`, `RK4 step` (one step from the same
   state) and `truth` (specific force and water velocity of the sensors' ground truth). Metric,
   per component i: max over the samples of |new - old| / max(|old|, 1e-9 S_i), S_i = max over
   the samples of |old_i| (the component's scale; the floor keeps a near-zero value from
   inflating the ratio).
2. Trajectories, one per scenario file (ros_ws/src/vessel_sim/scenarios/*.yaml) over its whole
   duration, with its initial state, environment, model and sensor overrides and seed. Commands:
   the scenario's open-loop `commands:` timeline where it has one; a ship's manoeuvre and a
   hydrofoil's foil-height law (the scenario's mode and setpoint, fed with the emulated sensors)
   are run on the old model at the scenario's control rate and their commands recorded, then
   replayed on the new one ("replayed"), and also run on the new model itself ("closed loop":
   where the open-loop craft is unstable, e.g. the hydrofoil's lateral motion in waves, a
   replayed sequence amplifies any last-bit difference exponentially); the ROV, the
   submarine's planes and the ship under its heading autopilot (the rudder) get a
   deterministic excitation instead of their controllers (sums of sines within the actuator
   limits), replayed. Figures: `trajectory`, per state component max over time of
   |new - old| / max(S, 1e-6 SI), S the scale (max over time |old|) of the component's vector
   (position, roll and pitch, linear velocity, angular velocity; heading and each actuator
   state on their own; heading difference wrapped), i.e. the error relative to the size of the
   quantity, not of a component that stays at rounding level (the lateral motion in a head
   sea); `sensors`, the same over every numeric field of every sample (a field's axes
   together; same seed: the same random draws). The scale of the worst component itself is
   printed beside it.
"""
import argparse
import fnmatch
import glob
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SRC = os.path.join(REPO, 'ros_ws', 'src')
G = 9.80665

# derivative cases: (name, vessel, model overrides, environment)
CASES = [
    ('rov calm', 'rov', {}, {}),
    ('rov current varying', 'rov', {}, {'current': {'speed': 0.35, 'direction': 2.1,
                                                    'variation': {'amplitude': 0.1,
                                                                  'period': 40.0}}}),
    ('submarine calm', 'submarine', {}, {}),
    ('submarine current', 'submarine', {}, {'current': {'speed': 0.5, 'direction': 0.7}}),
    ('ship calm', 'ship', {}, {}),
    ('ship wind+current', 'ship', {}, {'wind': {'speed': 18.0, 'direction': 4.0},
                                       'current': {'speed': 0.6, 'direction': 1.2,
                                                   'variation': {'amplitude': 0.2,
                                                                 'period': 500.0}}}),
    ('hydrofoil calm', 'hydrofoil', {}, {}),
    ('hydrofoil regular waves', 'hydrofoil', {},
     {'waves': {'type': 'regular', 'height': 0.61, 'period': 5.41, 'direction': 0.3}}),
    ('hydrofoil irregular waves', 'hydrofoil', {},
     {'waves': {'type': 'irregular', 'spectrum': 'jonswap', 'significant_height': 1.22,
                'peak_period': 5.5, 'components': 200, 'direction': 0.2}}),
    ('hydrofoil flap servos, waves', 'hydrofoil',
     {'model.flap_time_constant': 0.1, 'model.flap_rate_limit': 0.5},
     {'waves': {'type': 'regular', 'height': 1.0, 'period': 4.0, 'direction': 3.0}}),
]


# ---- the parent: inputs, workers, figures ------------------------------------------------------
def random_samples(vessel, n, rng, fields, size):
    """(t, states n x size, commands [{field: list}]) spread over the operating envelope."""
    u = rng.uniform
    x = np.zeros((n, size))
    x[:, 0:2] = u(-500.0, 500.0, (n, 2))
    x[:, 5] = u(0.0, 2.0 * math.pi, n)
    if vessel == 'rov':
        x[:, 2] = u(0.5, 14.0, n)
        x[:, 3:5] = u(-0.5, 0.5, (n, 2))
        x[:, 6:9] = u(-1.5, 1.5, (n, 3))
        x[:, 9:12] = u(-1.0, 1.0, (n, 3))
        x[:, 12:16] = u(-250.0, 250.0, (n, 4))
    elif vessel == 'submarine':
        x[:, 2] = u(-2.0, 300.0, n)
        x[:, 3] = u(-0.4, 0.4, n)
        x[:, 4] = u(-0.6, 0.6, n)
        x[:, 6] = u(-1.0, 13.0, n)
        x[:, 7:9] = u(-1.5, 1.5, (n, 2))
        x[:, 9:12] = u(-0.2, 0.2, (n, 3))
        x[:, 12:15] = u(-0.45, 0.45, (n, 3))
        x[:, 15:18] = u(-8000.0, 8000.0, (n, 3))
    elif vessel == 'ship':
        x[:, 6] = u(-4.0, 12.0, n)
        x[:, 7] = u(-2.5, 2.5, n)
        x[:, 11] = u(-0.04, 0.04, n)
        x[:, 12] = u(-0.62, 0.62, n)
        x[:, 13] = u(-1.0, 1.0, n)
        x[:, 14] = u(-1.0, 1.0, n)
        x[:, 15] = u(-16.0, 16.0, n)
    else:
        x[:, 2] = u(-4.2, -2.0, n)          # CG 2..4.2 m above calm water: some foils broach
        x[:, 3:5] = u(-0.12, 0.12, (n, 2))
        x[:, 6] = u(15.0, 22.0, n)
        x[:, 7:9] = u(-1.0, 1.0, (n, 2))
        x[:, 9:12] = u(-0.3, 0.3, (n, 3))
        if size > 12:
            x[:, 12:16] = u(-0.1, 0.1, (n, 4))
    commands = []
    for _ in range(n):
        cmd = {}
        for name, f in fields.items():
            if f['integer']:
                cmd[name] = [float(rng.integers(int(f['low']), int(f['high']) + 1))
                             for _ in range(f['size'])]
            else:
                wide = 1.2 if vessel == 'rov' else 1.0    # the ROV saturates demands itself
                cmd[name] = u(wide * f['low'], wide * f['high'], f['size']).tolist()
        if vessel == 'rov':   # also hit the dead band
            cmd['thrusters'] = [v * 0.005 if rng.random() < 0.2 else v
                                for v in cmd['thrusters']]
        commands.append(cmd)
    return u(0.0, 2000.0, n), x, commands


def excitation(vessel, fields):
    """Deterministic sums of sines within the command limits: {field: [(amp, period, phase)]}."""
    if vessel == 'rov':
        return {'thrusters': [[(30.0, 23.0, 0.0), (15.0, 7.0, 1.0)],
                              [(30.0, 29.0, 0.5), (15.0, 11.0, 2.0)],
                              [(25.0, 17.0, 1.5), (10.0, 5.0, 0.3)],
                              [(25.0, 19.0, 2.5), (10.0, 3.0, 0.7)]]}
    if vessel == 'submarine':
        return {'stern_planes': [[(0.03, 37.0, 0.0), (0.01, 9.0, 1.0)]],
                'fairwater_planes': [[(0.03, 53.0, 0.5)]],
                'rudder': [[(0.05, 61.0, 1.0), (0.02, 13.0, 0.2)]]}
    if vessel == 'ship':     # rudder only: the engine order stays at its trimmed value
        return {'rudder': [[(0.2, 240.0, 0.0), (0.05, 37.0, 1.0)]]}
    return {}


def scenario_jobs(pattern):
    from vessel_sim.scenario import load_scenario, vessel_parameters
    jobs = []
    for path in sorted(glob.glob(os.path.join(SRC, 'vessel_sim', 'scenarios', '*.yaml'))):
        name = os.path.basename(path)[:-5]
        if pattern and not fnmatch.fnmatch(name, pattern):
            continue
        w = load_scenario(path)
        if len(w['vessels']) != 1:          # a world of several: no one model to compare
            continue
        v = w['vessels'][0]
        params = vessel_parameters(v, ros=False)
        overrides = {k: p for k, p in params.items() if k.startswith(('model.', 'sensors.'))}
        jobs.append({'name': name, 'vessel': v['vessel'], 'seed': int(w['seed']),
                     'dt': v.get('dt'), 'duration': float(w['duration']),
                     'control_rate': float(w['control_rate']), 'overrides': overrides,
                     'initial': dict(v['initial']), 'environment': dict(w['environment']),
                     'timeline': v['commands'], 'nodes': v['nodes'],
                     'setpoints': v['setpoints']})
    return jobs


def run_worker(root, side, job, tmp):
    path = os.path.join(tmp, f'{side}.in.json')
    out = os.path.join(tmp, f'{side}.out.npz')
    with open(path, 'w') as f:
        json.dump(job, f)
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(
        [root, os.path.join(SRC, 'vessel_control'), os.environ.get('PYTHONPATH', '')]))
    env.pop('AMENT_PREFIX_PATH', None)   # each side reads its own params/ from its tree
    subprocess.run([sys.executable, os.path.abspath(__file__), '--worker', root, path, out],
                   check=True, env=env)
    return dict(np.load(out, allow_pickle=False))


def relative(new, old, floor_fraction=1e-9, floor=0.0, wrap=()):
    """Per component max over rows of |new - old| / max(|old|, floor_fraction * scale, floor)."""
    diff = new - old
    for j in wrap:
        diff[:, j] = (diff[:, j] + math.pi) % (2.0 * math.pi) - math.pi
    scale = np.max(np.abs(old), axis=0)
    den = np.maximum(np.maximum(np.abs(old), floor_fraction * scale), floor)
    with np.errstate(invalid='ignore', divide='ignore'):
        r = np.where(diff == 0.0, 0.0, np.abs(diff) / den)
    return np.max(r, axis=0) if r.size else np.zeros(old.shape[1:])


def trajectory_relative(new, old, groups, wrap=()):
    """Per component max over time of |new - old| / max(S_g, 1e-6), S_g the scale max over time
    |old| of the component's group (a vector's components together: position, velocity...)."""
    diff = new - old
    for j in wrap:
        diff[:, j] = (diff[:, j] + math.pi) % (2.0 * math.pi) - math.pi
    scale = np.max(np.abs(old), axis=0) if len(old) else np.zeros(old.shape[1:])
    group_scale = np.array([max(scale[i] for i in range(len(groups)) if groups[i] == g)
                            for g in groups])
    return np.max(np.abs(diff), axis=0) / np.maximum(group_scale, 1e-6)


def state_groups(names):
    """Vector groups of the state: position, roll-pitch, linear and angular velocity; heading and
    the actuator states on their own."""
    of = {'north': 'pos', 'east': 'pos', 'down': 'pos', 'roll': 'tilt', 'pitch': 'tilt',
          'u': 'vel', 'v': 'vel', 'w': 'vel', 'p': 'rate', 'q': 'rate', 'r': 'rate'}
    return [of.get(n, n) for n in names]


def worst(r, names, old=None):
    """The largest figure, its component and (with `old`) that component's scale max |old|."""
    i = int(np.argmax(r))
    scale = f', scale {np.max(np.abs(old[:, i])):.1e}' if old is not None else ''
    return f'{r[i]:.1e} ({names[i] if i < len(names) else i}{scale})'


def main(argv=None):
    ap = argparse.ArgumentParser(prog='scripts/compare_models', description=__doc__.split('\n')[0])
    ap.add_argument('--rev', default='071fbfe', help='git revision of the reference models')
    ap.add_argument('--only', default='', help='glob on case and scenario names, e.g. "ship*"')
    ap.add_argument('--samples', type=int, default=2000, help='random states per case')
    a = ap.parse_args(argv)
    sys.path.insert(0, os.path.join(SRC, 'vessel_sim'))
    new_root = os.path.join(SRC, 'vessel_sim')
    with tempfile.TemporaryDirectory() as tmp:
        old_tree = os.path.join(tmp, 'rev')
        os.makedirs(old_tree)
        archive = subprocess.run(['git', '-C', REPO, 'archive', a.rev, 'ros_ws/src/vessel_sim'],
                                 check=True, capture_output=True).stdout
        subprocess.run(['tar', '-x', '-C', old_tree], input=archive, check=True)
        old_root = os.path.join(old_tree, 'ros_ws', 'src', 'vessel_sim')
        print(f'reference: {a.rev} (git archive), this tree: {REPO}')
        pattern = f'*{a.only}*' if a.only and not any(c in a.only for c in '*?[') else a.only
        compare_derivatives(old_root, new_root, tmp, pattern, a.samples)
        compare_trajectories(old_root, new_root, tmp, pattern)


def compare_derivatives(old_root, new_root, tmp, pattern, samples):
    from vessel_sim.registry import model_class
    from vessel_sim.config import load_vessel_config
    cases = [c for c in CASES if not pattern or fnmatch.fnmatch(c[0], pattern)
             or fnmatch.fnmatch(c[1], pattern)]
    if not cases:
        return
    rng = np.random.default_rng(20261215)
    job = {'kind': 'derivatives', 'cases': []}
    for name, vessel, overrides, environment in cases:
        cfg = load_vessel_config(vessel, overrides=overrides)
        model = model_class(vessel)(cfg['model'])
        fields = {k: {'size': f.size, 'low': f.low, 'high': f.high, 'integer': f.integer}
                  for k, f in model.command_fields.items()}
        t, x, commands = random_samples(vessel, samples, rng, fields, model.state_size)
        job['cases'].append({'name': name, 'vessel': vessel, 'overrides': overrides,
                             'environment': environment, 't': t.tolist(), 'x': x.tolist(),
                             'commands': commands})
    old = run_worker(old_root, 'old', job, tmp)
    new = run_worker(new_root, 'new', job, tmp)
    print(f'== derivatives at {samples} random states per case: max over samples and components '
          'of |new - old| / max(|old|, 1e-9 x the component\'s scale)')
    for i, case in enumerate(job['cases']):
        parts = []
        for key, label in (('xdot', 'derivatives'), ('step', 'RK4 step'), ('truth', 'truth')):
            r = relative(new[f'{i}.{key}'], old[f'{i}.{key}'],
                         wrap=(5,) if key == 'step' else ())
            names = TRUTH_NAMES if key == 'truth' else [str(n) for n in old[f'{i}.names']]
            parts.append(f'{label} {worst(r, names)}')
        print(f'{case["name"]:32s} ' + ', '.join(parts))


def compare_trajectories(old_root, new_root, tmp, pattern):
    jobs = scenario_jobs(pattern)
    if not jobs:
        return
    print('== trajectories over each scenario\'s duration: max over time and components of '
          '|new - old| / max(max |old| of the component\'s vector, 1e-6); sensors: the same '
          'over every sample field. '
          '"replayed": the old run\'s commands replayed on the new model; "closed loop": the '
          'manoeuvre or law run on each model')
    for job in jobs:
        job['kind'] = 'trajectory'
        old = run_worker(old_root, 'old', job, tmp)
        figures = [('replayed', dict(job, replay={'k': old['cmd_k'].tolist(),
                                                   'values': old['cmd_values'].tolist()}))]
        if str(old['closed_loop']) == 'yes':
            figures.append(('closed loop', job))
        parts = []
        for label, spec in figures:
            new = run_worker(new_root, 'new', spec, tmp)
            names = [str(n) for n in old['state_names']]
            r = trajectory_relative(new['x'], old['x'], state_groups(names), wrap=(5,))
            labels = [str(n) for n in old['sensor_names']]
            s = trajectory_relative(new['sensors'], old['sensors'],
                                    [n.split('[')[0] for n in labels]) if labels else None
            sensors = worst(s, labels, old['sensors']) if s is not None else 'none'
            parts.append(f'{label}: trajectory {worst(r, names, old["x"])}, sensors {sensors}')
        print(f'{job["name"]:38s} {len(old["x"]) - 1:6d} steps, commands {old["source"]}; '
              + '; '.join(parts))


def state_names(model):
    """The names of a model's state vector: the twelve rigid-body ones, then its own."""
    return 'north east down roll pitch heading u v w p q r'.split() + list(model.extra_state_names)


TRUTH_NAMES = 'fx fy fz water_u water_v water_w'.split()


# ---- the workers: run one side ----------------------------------------------------------------
def worker(root, path, out):
    sys.path.insert(0, root)
    with open(path) as f:
        job = json.load(f)
    result = derivatives_worker(root, job) if job['kind'] == 'derivatives' \
        else trajectory_worker(root, job)
    np.savez(out, **result)


def _simulation(root, vessel, seed=1, overrides=None, initial=None, environment=None, dt=None):
    from vessel_sim.simulation import Simulation
    return Simulation.from_config(vessel, seed=seed, overrides=overrides, initial=initial,
                                  environment=environment, dt=dt,
                                  params_file=os.path.join(root, 'params', f'{vessel}.yaml'))


def derivatives_worker(root, job):
    from vessel_sim.models.base import rk4_step
    result = {}
    for i, case in enumerate(job['cases']):
        sim = _simulation(root, case['vessel'], overrides=case['overrides'],
                          environment=case['environment'])
        model, env = sim.model, sim.env
        xdot, step, truth = [], [], []
        for t, x, c in zip(case['t'], case['x'], case['commands']):
            x = np.array(x)
            cmd = {k: np.array(v, dtype=float) for k, v in c.items()}
            xdot.append(model.derivatives(t, x, cmd, env))
            tr = model.truth(t, x, cmd, env)
            truth.append(np.concatenate([tr.specific_force, tr.water_velocity]))
            step.append(rk4_step(model, t, x.copy(), cmd, env, sim.dt))
        result[f'{i}.xdot'], result[f'{i}.step'] = np.array(xdot), np.array(step)
        result[f'{i}.truth'] = np.array(truth)
        result[f'{i}.names'] = np.array(state_names(model), dtype=str)
    return result


def trajectory_worker(root, job):
    sim = _simulation(root, job['vessel'], job['seed'], job['overrides'], job['initial'],
                      job['environment'], job['dt'])
    n_steps = int(round(job['duration'] / sim.dt))
    every = max(1, int(round(1.0 / (job['control_rate'] * sim.dt))))
    driver, source = make_driver(job, sim)
    timeline = sorted((int(round(item.get('t', 0.0) / sim.dt)), i, item)
                      for i, item in enumerate(job['timeline'] or []))
    replay = job.get('replay')
    closed_loop = 'yes' if driver is not None and not source.startswith('sines') else 'no'
    if replay:
        pending = {}
        for k, values in zip(replay['k'], replay['values']):
            pending.setdefault(k, []).append(values)
    xs, sensors, sensor_names = [sim.x.copy()], [], None
    cmd_k, cmd_values, names = [], [], sorted(sim.model.command_fields)
    sizes = [sim.model.command_fields[n].size for n in names]
    for k in range(n_steps):
        while timeline and timeline[0][0] <= k:
            sim.set_command(timeline_values(timeline.pop(0)[2], sim.model.command_fields))
        samples = sim.sample_sensors()
        if replay:
            for values in pending.get(k, []):
                sim.cmd.update(split(values, names, sizes))
        elif driver is not None and k % every == 0:
            sim.set_command(driver(sim, samples))
            cmd_k.append(k)
            cmd_values.append(np.concatenate([sim.cmd[n] for n in names]))
        row, labels = flatten_samples(samples)
        if row:
            sensors.append(row)
            sensor_names = sensor_names or labels
        sim.step()
        xs.append(sim.x.copy())
    width = max((len(r) for r in sensors), default=0)
    sensors = np.array([r + [np.nan] * (width - len(r)) for r in sensors]) if sensors \
        else np.zeros((0, 0))
    return {'x': np.array(xs), 'sensors': np.nan_to_num(sensors, nan=0.0, posinf=1e300,
                                                        neginf=-1e300),
            'sensor_names': np.array(sensor_names or [], dtype=str),
            'state_names': np.array(state_names(sim.model), dtype=str),
            'cmd_k': np.array(cmd_k, dtype=int),
            'cmd_values': np.array(cmd_values, dtype=float).reshape(len(cmd_k), sum(sizes)),
            'source': np.array(source), 'closed_loop': np.array(closed_loop)}


def split(values, names, sizes):
    out, i = {}, 0
    for n, size in zip(names, sizes):
        out[n] = np.array(values[i:i + size], dtype=float)
        i += size
    return out


def timeline_values(item, fields):
    """A scenario `commands:` entry as command values (the plant's topic -> field mapping)."""
    f = item.get('fields') or {}
    topic = item['topic']
    if topic == 'cmd/ballast':
        values = {'pump_lineup': f.get('lineup', 0), 'pump_rate': f.get('rate_fraction', 0.0)}
    elif topic == 'cmd/control_surfaces':
        values = {k: f.get(k, 0.0) for k in ('rudder', 'stern_planes', 'fairwater_planes')}
    else:
        raise ValueError(f'compare_models: no mapping for timeline topic {topic}')
    return {k: v for k, v in values.items() if k in fields}


def flatten_samples(samples):
    row, labels = [], []
    for name, m in samples:
        if m is None:
            continue
        for field, value in vars(m).items():
            if isinstance(value, (bool, int, float, np.ndarray, np.floating, np.bool_)):
                for j, v in enumerate(np.atleast_1d(np.asarray(value, dtype=float))):
                    row.append(float(v))
                    labels.append(f'{name}.{field}' + (f'[{j}]' if np.ndim(value) else ''))
    return row, labels


def make_driver(job, sim):
    """The command source of a scenario: (callable(sim, samples) -> values or None, label)."""
    vessel = job['vessel']
    if vessel == 'ship' and job['nodes'][0].get('executable') == 'manoeuvre':
        from vessel_sim.manoeuvres import Observation, make_manoeuvre
        p = dict(job['nodes'][0].get('parameters') or {})
        kind = p.get('manoeuvre', 'turning')
        angle = p.get('rudder_angle', 35.0)
        args = {'turning': dict(rudder_deg=angle, side=p.get('side', 'port')),
                'zigzag': dict(rudder_deg=angle, check_deg=p.get('check_angle', angle),
                               first_side=p.get('first_side', 'starboard')),
                'spiral': dict(rudder_steps_deg=p.get('rudder_steps'), hold=p.get('hold', 600.0)),
                'reverse_spiral': dict(rate_steps_deg=p.get('rate_steps'),
                                       hold=p.get('hold', 600.0)),
                'crash_stop': {}}[kind]
        manoeuvre = make_manoeuvre(kind, execute_time=p.get('execute_time', 0.0), **args)

        def ship(s, samples):
            x = s.x
            rudder, engine = manoeuvre.update(s.t, Observation(x[5], x[11], x[6], x[14]))
            return {'rudder': rudder, 'engine_order': engine}
        return ship, f'{kind} manoeuvre'
    if vessel == 'hydrofoil':
        from vessel_control.laws.foil_height import FoilHeightLaw
        from vessel_sim.models.hydrofoil import FLAPS
        mode = (job['nodes'][0].get('parameters') or {}).get('mode', 'nagara1974')
        fields = job['setpoints'][0]['fields']
        setpoint = (fields['height'], fields.get('pitch', 0.0), fields.get('roll', 0.0))
        law = FoilHeightLaw(mode, dt=sim.dt, gravity=sim.env.gravity)
        last = {}

        def foils(s, samples):
            last.update({n: m for n, m in samples if m is not None})
            imu = last['imu']
            flaps = law.update(s.t, last['height'].range, imu.orientation[0],
                               imu.orientation[1], imu.linear_acceleration, setpoint)
            return dict(zip(FLAPS, (float(f) for f in flaps)))
        return foils, f'foil_height {mode} law'
    sines = excitation(vessel, sim.model.command_fields)
    if not job['nodes']:       # an open-loop scenario: its timeline only
        return None, 'timeline'

    def excite(s, samples):
        return {name: [sum(a * math.sin(2.0 * math.pi * s.t / period + phase)
                           for a, period, phase in terms) for terms in per]
                for name, per in sines.items()}
    label = 'sines' + (' + timeline' if job['timeline'] else '')
    return excite, label


if __name__ == '__main__':
    if len(sys.argv) > 1 and sys.argv[1] == '--worker':
        worker(*sys.argv[2:5])
    else:
        main()
