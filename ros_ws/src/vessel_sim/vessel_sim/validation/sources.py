"""The sources' own equations, computed: the figures that the sibling rows of source-inconsistent
rows expect, and those their causes quote (tests/test_validation_sources.py checks the statement
files against them). `python -m vessel_sim.validation.sources` prints them. No ROS.

Hydrofoil (docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions): the
thesis's pitch-heave equations with its own coefficients C1..C9 (the -32.2 theta term
included), its sensor height h_S = -Z + (U/s + L_XH) theta, closed as its listing closes them
(5 deg/ft on the forward flap, -98 deg/rad on the aft flap, both limited to +-5 deg); its roll
equation phi/dS = -0.1/s^2 (rad per deg) closed with -82 deg/rad through the listing's lead
network (1 + 0.667 s)/(1 + 0.0667 s). Responses from rest (or the run's initial offset),
measured as the runs' summaries measure them (metrics/hydrofoil.py response).

ROV: the slides' thrust table, as the statement rows give it, and the exponent n of
T ~ V^n it follows (the motor equation's steady state k_q W|W| = k_v V with T ~ W|W| gives 1).
"""
import math

import numpy as np

from ..metrics.hydrofoil import response
from .figures import natural_frequency, slowest_root, thrust_exponent

DEG = math.pi / 180.0

# ---- hydrofoil: the thesis's transfer functions ------------------------------------------------
C1, C2, C3, C4, C5 = 10.791, 0.063, 0.083, 0.0394, 7.61      # thesis L1163-1169
C6, C7, C8, C9 = 76.33, 32.2, 1.04, 1.215
U, L_XH = 60.0, 68.0                  # ft/s; ft, the height sensor's arm
K_HEIGHT, K_PITCH, K_ROLL = 5.0, -98.0, -82.0     # deg/ft, deg/rad, deg/rad (the listing)
FLAP_LIMIT = 5.0                      # deg
LEAD, LAG = 0.667, 0.0667             # s
ROLL_PER_DEG = -0.1                   # rad/s^2 per deg of differential flap (4-20)
DT, SUBSTEPS = 0.025, 10              # s: the listing's step, RK4 substeps within it

# the thesis's runs: (height step [ft], initial pitch [deg], forward flap only, duration [s])
PITCH_HEAVE_RUNS = {'s1': (2.0, 0.0, False, 10.0), 's2': (-2.0, 0.0, False, 10.0),
                    's3': (0.0, 2.0, False, 10.0), 's4': (0.0, -2.0, False, 10.0),
                    's7': (2.0, 0.0, True, 30.0)}
ROLL_RUNS = {'s5': 2.0, 's6': -2.0}   # initial roll [deg], 10 s


def _rk4(f, x, duration):
    """Samples of x every DT from 0 to `duration`."""
    h = DT / SUBSTEPS
    out = [x]
    for _ in range(int(round(duration / DT))):
        for _ in range(SUBSTEPS):
            k1 = f(x)
            k2 = f(x + 0.5 * h * k1)
            k3 = f(x + 0.5 * h * k2)
            k4 = f(x + h * k3)
            x = x + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        out.append(x)
    return np.arange(len(out)) * DT, np.array(out)


def _sensor_height(x):
    theta, _, z, _, theta_integral = x.T
    return L_XH * theta - z + U * theta_integral


def _pitch_heave_rates(step, forward_only):
    def f(x):
        theta, q, _, w, _ = x
        d_f = float(np.clip(K_HEIGHT * (step - _sensor_height(x)), -FLAP_LIMIT, FLAP_LIMIT))
        d_a = 0.0 if forward_only else float(np.clip(-K_PITCH * theta, -FLAP_LIMIT,
                                                     FLAP_LIMIT))
        return np.array([q, -C1 * q + C2 * w + C3 * d_f - C4 * d_a, w,
                         -C5 * w + C6 * q + C7 * theta - C8 * d_f - C9 * d_a, theta])
    return f


def hydrofoil_thesis_response(run, roll_damping=0.0):
    """Rise time [s] and overshoot [%] of a thesis run (s1..s7) by the thesis's own equations:
    the sensor height for the height steps, the pitch or roll for the recoveries (with a roll
    damping [1/s] the thesis's roll equation leaves out, when given)."""
    if run in ROLL_RUNS:
        t, x = _rk4(_roll_rates(roll_damping), np.array([ROLL_RUNS[run] * DEG, 0.0, 0.0]), 10.0)
        y, ref = x[:, 0], 0.0
    else:
        step, pitch0, forward_only, duration = PITCH_HEAVE_RUNS[run]
        t, x = _rk4(_pitch_heave_rates(step, forward_only),
                    np.array([pitch0 * DEG, 0.0, 0.0, 0.0, 0.0]), duration)
        y, ref = (_sensor_height(x), step) if step else (x[:, 0], 0.0)
    r = response(t, y, y[0], ref)
    return {'rise_time': r['rise_time'], 'overshoot_pct': r['overshoot_pct']}


def _roll_rates(roll_damping):
    # [phi, p, xi]: the lead network as K3 (r e + (1 - r) xi), xi' = (e - xi)/LAG, e = -phi
    r = LEAD / LAG

    def f(x):
        phi, p, xi = x
        d_s = float(np.clip(K_ROLL * (r * -phi + (1.0 - r) * xi), -FLAP_LIMIT, FLAP_LIMIT))
        return np.array([p, roll_damping * p + ROLL_PER_DEG * d_s, (-phi - xi) / LAG])
    return f


def hydrofoil_thesis_roots(loop):
    """Closed-loop roots of the thesis's own equations without the flap limit: 'mimo' (the
    pitch-heave loops, the sensor height's integral state's zero root left out) or 'roll'."""
    if loop == 'roll':
        r = LEAD / LAG
        a = np.array([[0.0, 1.0, 0.0],
                      [-ROLL_PER_DEG * K_ROLL * r, 0.0, ROLL_PER_DEG * K_ROLL * (1.0 - r)],
                      [-1.0 / LAG, 0.0, -1.0 / LAG]])
        return np.linalg.eigvals(a)
    # [theta, q, Z, w, integral of theta]; dF = -K1 h_S, dA = -K2 theta
    a = np.zeros((5, 5))
    a[0, 1] = a[2, 3] = a[4, 0] = 1.0
    a[1] = [0.0, -C1, 0.0, C2, 0.0]
    a[3] = [C7, C6, 0.0, -C5, 0.0]
    b = np.array([[0.0, 0.0], [C3, -C4], [0.0, 0.0], [-C8, -C9], [0.0, 0.0]])
    k = np.array([[-K_HEIGHT * L_XH, 0.0, K_HEIGHT, 0.0, -K_HEIGHT * U],
                  [-K_PITCH, 0.0, 0.0, 0.0, 0.0]])
    roots = np.linalg.eigvals(a + b @ k)
    return roots[np.abs(roots) > 1e-9]


# ---- ROV: the slides' thrust table ------------------------------------------------------------
def rov_thrust_table(rows, axis):
    """{voltage: thrust in N (N m for yaw)} of the table, from the statement rows."""
    from .statements import parse_value
    prefix = f'rov.thrust_table.{axis}.'
    return {float(r['measure']['args']['voltage']): parse_value(r['expected'])[0]
            for r in rows if r['id'].startswith(prefix) and 'voltage' in r['measure']['args']}


def main():
    print('hydrofoil, the thesis\'s own equations (rise time 10-90 %, overshoot):')
    for run in list(PITCH_HEAVE_RUNS) + list(ROLL_RUNS):
        r = hydrofoil_thesis_response(run)
        print(f"  {run}: {r['rise_time']:.4f} s, {r['overshoot_pct']:.2f} %")
    mimo, roll = hydrofoil_thesis_roots('mimo'), hydrofoil_thesis_roots('roll')
    print(f'  mimo roots {np.round(np.sort_complex(mimo), 3)}: natural frequency '
          f'{natural_frequency(mimo):.4f} rad/s')
    print(f'  roll roots {np.round(np.sort_complex(roll), 3)}: slowest {slowest_root(roll):.4f}'
          ' 1/s')
    from .extractors import _hydrofoil_jacobian
    damping = _hydrofoil_jacobian()[0][('p', 'p')]
    r = hydrofoil_thesis_response('s5', damping)
    print(f"  s5 with the plant's roll damping {damping:.2f} 1/s: {r['rise_time']:.4f} s, "
          f"{r['overshoot_pct']:.2f} %")
    from .statements import load_rows
    rows = load_rows()
    print('rov, the slides\' thrust table: thrust ~ V^n')
    for axis in ('surge', 'sway', 'heave', 'yaw'):
        table = rov_thrust_table(rows, axis)
        print(f'  {axis}: n = {thrust_exponent(table):.3f}; by the motor equation from the 3.0 V '
              'row: ' + ', '.join(f'{v:g} V {table[3.0] * v / 3.0:.2f}' for v in sorted(table)))


if __name__ == '__main__':
    main()
