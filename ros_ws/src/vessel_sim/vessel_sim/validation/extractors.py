"""Named measures of the validation rows that are not a summary key. No ROS.

Run extractors take the run (`runs.Run`: its summary and bag) first; library extractors compute
a statement from the models alone (the ROV's identification rows, thrust table and top speed,
the ship's design point and engine, the hydrofoil's linear coefficients and design roots).
Every extractor returns SI, except the hydrofoil's coefficients, which come in the thesis's own
units (the rows name them).
"""
import functools
import math

import numpy as np

from ..config import load_vessel_config
from ..environment.world import Environment
from ..registry import model_class
from ..units import to_si
from .figures import natural_frequency, slowest_root, thrust_exponent

FT = 0.3048
DEG = math.pi / 180.0


# ---- time series of a run --------------------------------------------------------------------
def _signal(run, topic, field):
    s = run.series(topic)
    return np.asarray(s['t'], float), np.asarray(s[field], float)


def mean_over(run, topic, field, start, end):
    """Mean of a field over [start, end] s."""
    t, y = _signal(run, topic, field)
    return float(np.mean(y[(t >= start) & (t <= end)]))


def peak_abs(run, topic, field):
    """Largest magnitude of a field."""
    return float(np.max(np.abs(_signal(run, topic, field)[1])))


def peak_rate(run, topic, field):
    """Largest magnitude of a field's rate between consecutive samples."""
    t, y = _signal(run, topic, field)
    return float(np.max(np.abs(np.diff(y) / np.diff(t))))


def time_of_peak(run, topic, field, start, end):
    """Time of the largest magnitude of a field within [start, end] s."""
    t, y = _signal(run, topic, field)
    sel = (t >= start) & (t <= end)
    return float(t[sel][np.argmax(np.abs(y[sel]))])


def _zero_crossing(t, y, settle=5.0, reference=20.0):
    """First time after `reference` s at which y has left the sign it held on average over
    [settle, reference] s (the first seconds are start-up: filters and planes settling)."""
    sign = np.sign(np.mean(y[(t >= settle) & (t <= reference)]))
    idx = np.nonzero((t > reference) & (np.sign(y) != sign))[0]
    return float(t[idx[0]]) if idx.size else math.nan


def zero_crossing_lag(run, a, b):
    """Time of the first zero crossing of signal a less that of signal b (each {topic, field})."""
    return _zero_crossing(*_signal(run, a['topic'], a['field'])) - \
        _zero_crossing(*_signal(run, b['topic'], b['field']))


# ---- models ----------------------------------------------------------------------------------
def _model(vessel):
    cfg = load_vessel_config(vessel)
    return model_class(vessel)(cfg['model']), cfg


# ---- ROV: identification, thrust table, top speed --------------------------------------------
AXES = {'surge': 0, 'sway': 1, 'heave': 2, 'yaw': 3}
VELOCITY = {'surge': 6, 'sway': 7, 'heave': 8, 'yaw': 11}
# per-thruster demand pattern giving a positive force on each axis (the distribution table's
# signs): F1, F2 forward; F3 port-and-down, F4 starboard-and-down
PATTERN = {'surge': (1, 1, 0, 0), 'sway': (0, 0, -1, 1), 'heave': (0, 0, 1, 1),
           'yaw': (1, -1, 0, 0)}
POSITIVE = {'forward', 'starboard', 'down'}
ID_LEVELS = (10.0, 20.0, 35.0, 50.0, 65.0)       # N per thruster, inside both thrust limits
ID_TIME = 80.0                                  # s to a steady state (slowest: heave, 13 s)


def _rov_frame():
    """The ROV in still water without its tether. The model takes the slides' identified
    coefficients as the frame's own drag and adds the tether on top of them (docs/rov.md#tether),
    so the identification rows identify the frame alone (with the tether, a steady run reads its
    drag too: 38 instead of 5.9 N s/m in sway); the top speed is a scenario with the tether."""
    from ..simulation import Simulation
    return Simulation.from_config('rov', seed=0, overrides={'model.tether_length': 0.0},
                                  environment={'current': {'speed': 0.0}})


def _rov_run(sim, demand, duration, record=False):
    """Run the ROV from rest at its initial depth under a constant demand; the final state (or
    every state) and the generalised force of the produced thrusts."""
    from ..models.rov import thrusts
    sim.x = sim.model.initial_state({'down': 20.0})
    sim.k = 0
    sim.set_command({'thrusters': list(demand)})
    model, rho = sim.model, sim.env.water_density
    states, forces = [], []
    for _ in range(int(round(duration / sim.dt))):
        sim.step()
        if record or _ == int(round(duration / sim.dt)) - 1:
            x = sim.x
            produced = thrusts(model.kernel_params, x[12:16], x[6], x[7], x[8], x[11], rho)
            states.append(x.copy())
            forces.append(model.configuration @ np.asarray(produced))
    return np.array(states), np.array(forces)


@functools.lru_cache(maxsize=None)
def _rov_fit(axis, direction):
    """(b, c, n): least squares of F = b x + c x|x| + n over steady runs at ID_LEVELS, the
    slides' per-axis model with its constant term (net buoyancy in heave)."""
    sim = _rov_frame()
    sign = 1.0 if direction in POSITIVE else -1.0
    xs, fs = [], []
    for level in ID_LEVELS:
        demand = [sign * level * p for p in PATTERN[axis]]
        states, forces = _rov_run(sim, demand, ID_TIME)
        xs.append(states[-1][VELOCITY[axis]])
        fs.append(forces[-1][AXES[axis]])
    x = np.asarray(xs)
    A = np.column_stack([x, x * np.abs(x), np.ones_like(x)])
    return tuple(np.linalg.lstsq(A, np.asarray(fs), rcond=None)[0])


def rov_identified_drag(axis, direction, term):
    """Linear or quadratic drag coefficient of one axis and direction, identified from steady
    runs as the slides do (docs/rov.md#direction-dependent-drag)."""
    b, c, _ = _rov_fit(axis, direction)
    return float(b if term == 'linear' else c)


def rov_identified_inertia(axis, level=50.0, duration=6.0):
    """Inertia (incl. added mass) fitted to the transient from rest under a thrust step:
    m = sum((F - D(x)) a) / sum(a^2), D from the identified drag of that direction."""
    sim = _rov_frame()
    states, forces = _rov_run(sim, [level * p for p in PATTERN[axis]], duration, record=True)
    direction = {'surge': 'forward', 'sway': 'starboard', 'heave': 'down', 'yaw': 'starboard'}
    b, c, n = _rov_fit(axis, direction[axis])
    x = states[:, VELOCITY[axis]]
    a = np.gradient(x, sim.dt)
    net = forces[:, AXES[axis]] - (b * x + c * x * np.abs(x) + n)
    return float(np.sum(net * a) / np.sum(a * a))


def rov_thrust_at_voltage(axis, voltage):
    """Steady bollard force (moment for yaw) of the thrusters of one axis each held at the
    voltage, signs as the distribution table: shaft speed from k_q W|W| = k_v V, thrust of
    the model at zero advance speed."""
    from ..models.rov import thrusts
    model, _ = _model('rov')
    volts = voltage * np.asarray(PATTERN[axis], float)
    omega = np.sign(volts) * np.sqrt(model.motor_kv * np.abs(volts) / model.motor_kq)
    produced = thrusts(model.kernel_params, omega, 0.0, 0.0, 0.0, 0.0, 1025.0)
    return float(abs((model.configuration @ np.asarray(produced))[AXES[axis]]))


def rov_thrust_exponent(axis, voltages):
    """n of the model's bollard force ~ V^n over the voltages (rov_thrust_at_voltage)."""
    return thrust_exponent({v: rov_thrust_at_voltage(axis, v) for v in voltages})


# ---- ship: design point and engine -----------------------------------------------------------
TWO_PI = 2.0 * math.pi


def ship_design_point(speed, quantity):
    """Straight calm-water run at `speed`: shaft speed [rad/s] or power delivered to the
    propeller [W] (the model's trimmed steady state)."""
    model, _ = _model('ship')
    omega, _ = model.steady_state(to_si(speed))
    if quantity == 'rpm':
        return float(omega)
    n = omega / TWO_PI
    _, torque, _ = model.propeller(to_si(speed), n)
    return float(torque * omega)


def ship_turbine_power(steam, speed, less_friction=False):
    """Turbine power [W] at a steam fraction and shaft speed (less the shaft friction: the
    power at the propeller shaft)."""
    model, _ = _model('ship')
    omega = to_si(speed)
    q_t, q_f, _ = model.shaft_torques(steam, omega / TWO_PI, 0.0)
    return float((abs(q_t) - (abs(q_f) if less_friction else 0.0)) * abs(omega))


def ship_friction_share():
    """Shaft friction at 110 RPM in % of the propeller torque left at full steam."""
    model, _ = _model('ship')
    q_t, q_f, _ = model.shaft_torques(1.0, 110.0 / 60.0, 0.0)
    return float(100.0 * q_f / (q_t - q_f))


# ---- hydrofoil: linearisation about the listing's trim ---------------------------------------
HF = {'down': 2, 'roll': 3, 'pitch': 4, 'w': 8, 'p': 9, 'q': 10}
STEP = {'down': 0.01, 'roll': 1e-4, 'pitch': 1e-4, 'w': 0.01, 'p': 1e-4, 'q': 1e-4}
FLAP_STEP = 0.5 * DEG


@functools.lru_cache(maxsize=None)
def _hydrofoil_jacobian():
    """Central differences of (down', w', q', p') about the trim at 11.5 ft, level, zero flaps:
    {(output, input): derivative} in SI, inputs the states of HF and the flaps (rad), the
    aft outboard pair driven antisymmetrically as 'roll_flaps' (starboard +, port -)."""
    model, cfg = _model('hydrofoil')
    env = Environment(dict(cfg.get('environment') or {}), seed=0)
    x0 = model.initial_state(cfg.get('initial') or {})
    base = model.default_command()

    def rates(dx=None, flaps=None):
        x = x0.copy()
        for k, v in (dx or {}).items():
            x[HF[k]] += v
        cmd = {k: v.copy() for k, v in base.items()}
        for k, v in (flaps or {}).items():
            cmd[k] = cmd[k] + v
        return model.derivatives(0.0, x, cmd, env)

    out_index = {'down': 2, 'w': 8, 'q': 10, 'p': 9}
    jac = {}
    perturb = {k: ({k: STEP[k]}, None) for k in HF}
    perturb['flap_forward'] = (None, {'flap_forward': FLAP_STEP})
    perturb['flap_aft_mid'] = (None, {'flap_aft_mid': FLAP_STEP})
    perturb['roll_flaps'] = (None, {'flap_aft_starboard': FLAP_STEP, 'flap_aft_port': -FLAP_STEP})
    for name, (dx, flaps) in perturb.items():
        h = STEP.get(name, FLAP_STEP)
        neg = ({k: -v for k, v in dx.items()} if dx else None,
               {k: -v for k, v in flaps.items()} if flaps else None)
        d = (rates(dx, flaps) - rates(*neg)) / (2.0 * h)
        for o, i in out_index.items():
            jac[(o, name)] = float(d[i])
    return jac, float(model.speed)


def hydrofoil_linear_coefficient(name):
    """The thesis's C1..C9 of theta'' + C1 theta' - C2 Z' = C3 dF - C4 dA and
    Z'' + C5 Z' - C6 theta' - C7 theta = -C8 dF - C9 dA (Z = integral of w, + down; flap
    angles in degrees), in the thesis's units (ft, s, rad, deg)."""
    J, _ = _hydrofoil_jacobian()
    c = {'C1': -J[('q', 'q')], 'C2': J[('q', 'w')] * FT, 'C3': J[('q', 'flap_forward')] * DEG,
         'C4': -J[('q', 'flap_aft_mid')] * DEG, 'C5': -J[('w', 'w')],
         'C6': J[('w', 'q')] / FT, 'C7': J[('w', 'pitch')] / FT,
         'C8': -J[('w', 'flap_forward')] / FT * DEG, 'C9': -J[('w', 'flap_aft_mid')] / FT * DEG}
    return float(c[name])


def _pitch_heave(J, with_depth_kinematics):
    """A, B of [z, w, theta, q] with inputs [dF, dA] (rad): z the body heave displacement
    (Z' = w, the thesis's design model) or the CG depth (the plant's z' = w - U theta)."""
    cols = ('down', 'w', 'pitch', 'q')
    A = np.zeros((4, 4))
    A[0, 1] = 1.0
    A[2, 3] = 1.0
    if with_depth_kinematics:
        A[0] = [J[('down', c)] for c in cols]
    A[1] = [J[('w', c)] for c in cols]
    A[3] = [J[('q', c)] for c in cols]
    B = np.array([[0.0, 0.0], [J[('w', 'flap_forward')], J[('w', 'flap_aft_mid')]],
                  [0.0, 0.0], [J[('q', 'flap_forward')], J[('q', 'flap_aft_mid')]]])
    if with_depth_kinematics:
        B[0] = [J[('down', 'flap_forward')], J[('down', 'flap_aft_mid')]]
    return A, B


def hydrofoil_open_loop_pole(near):
    """The eigenvalue of the linearised pitch-heave model (the thesis's states) nearest `near`."""
    J, _ = _hydrofoil_jacobian()
    A, _ = _pitch_heave(J, False)
    eig = np.linalg.eigvals(A)
    return float(np.real(eig[np.argmin(np.abs(eig - near))]))


SENSOR_ARM = 68.0 * FT
K_HEIGHT = 5.0 * DEG / FT          # K1, deg/ft
K_PITCH = -98.0 * DEG / 1.0        # K2, deg/rad
K_AFT = -47.0 * DEG / FT           # the aft-only height gain
K_ROLL = -82.0 * DEG               # K3, deg/rad
LEAD, LAG = 0.667, 0.0667          # (1 + 0.667 s)/(1 + 0.0667 s)


def _closed_loop(loop):
    J, _ = _hydrofoil_jacobian()
    if loop == 'roll':
        # [phi, p, filter]: phi' = p; p' = Lphi phi + Lp p + Ld dS; dS = K3 LL(s) (-phi) with
        # LL = a/b + (1 - a/b)/(1 + b s) realised by xi' = (-phi - xi)/b
        Lphi, Lp, Ld = J[('p', 'roll')], J[('p', 'p')], J[('p', 'roll_flaps')]
        r = LEAD / LAG
        return np.array([[0.0, 1.0, 0.0],
                         [Lphi - Ld * K_ROLL * r, Lp, Ld * K_ROLL * (1.0 - r)],
                         [-1.0 / LAG, 0.0, -1.0 / LAG]])
    A, B = _pitch_heave(J, True)
    # height error h_ref - h_S with h_S = -z + L_XH theta: a state feedback on (z, theta)
    height = np.array([1.0, 0.0, -SENSOR_ARM, 0.0])
    K = np.zeros((2, 4))
    if loop in ('forward_only', 'mimo'):
        K[0] = K_HEIGHT * height
    if loop == 'mimo':
        K[1] = K_PITCH * np.array([0.0, 0.0, -1.0, 0.0])
    if loop == 'aft_only':
        K[1] = K_AFT * height
    return A + B @ K


def hydrofoil_design_roots(loop, quantity):
    """Natural frequency [rad/s] or damping ratio of the dominant (slowest) pair of roots of a
    closed loop of the linearised plant with the thesis's gains: 'forward_only' (K = 5 deg/ft on
    the forward flap), 'aft_only' (-47 deg/ft on the aft flap), 'mimo' (K1 = 5 deg/ft,
    K2 = -98 deg/rad) or 'roll' (K3 = -82 deg/rad through the lead network)."""
    eig = np.linalg.eigvals(_closed_loop(loop))
    pair = eig[np.argsort(np.abs(eig))[:2]]
    wn = natural_frequency(eig)
    return float(wn if quantity == 'natural_frequency' else -np.real(pair.sum()) / (2.0 * wn))


def hydrofoil_design_slowest_root(loop):
    """Real part [1/s] of the slowest root of a closed loop of the linearised plant with the
    thesis's gains (loops as hydrofoil_design_roots)."""
    return slowest_root(np.linalg.eigvals(_closed_loop(loop)))
