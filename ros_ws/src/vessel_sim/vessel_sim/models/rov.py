"""Open-frame harbour inspection ROV (docs/rov.md): four per-axis identified DOF, passive
roll/pitch, four thrusters with shaft dynamics. No ROS imports.

Dynamics (docs/rov.md#per-axis-dynamics), for each controlled axis i in surge, sway, heave, yaw:

    m_i a_i = -b_i(s) x_i - c_i(s) x_i|x_i| + F_i + n_i

with x_i the velocity RELATIVE TO THE WATER and b, c chosen by the sign s of x_i (the open frame
drags differently forward/backward, port/starboard, up/down, and per turning direction). m_i are
the identified inertias including added mass. The seed's per-axis model has no Coriolis or
cross-coupling terms and neither has this one.

Current: the per-axis equations act on nu_r = nu - nu_c (nu_c = R' v_c, the current in body axes),
as for an irrotational current in Fossen (2021, Sec. 10.3). The earth-relative body velocity in the
state then changes by nu' = nu_r' + nu_c', nu_c' = -omega x nu_c + R' dv_c/dt. The current's own
acceleration dv_c/dt is neglected: the environment's slow variation (amplitude A, period P)
accelerates the water by at most 2 pi A / P (1e-3 m/s^2 for 0.05 m/s over 300 s), an inertial
force m_i * dv_c/dt below 0.15 N, under 1 % of the drag at the current speed.

Roll and pitch (not identified in the seed; [CHOICE] parameters documented in params/rov.yaml):
centre of buoyancy a height BG above the centre of gravity (the origin), restoring moments
K = -B BG cos(theta) sin(phi), M = -B BG sin(theta); linear + quadratic damping; the horizontal
drag acts at a centre of pressure `drag_centre_height` above the CG, so the current and the
vehicle's motion tilt it slightly (something for the inclinometer to measure). Weight and
buoyancy also give the usual tilt-dependent force components (Fossen's g(eta)).

Thrusters (docs/rov.md#thrusters): the `thrusters` list of the parameter file
(models/thrusters.py), four of them, whose thrust pushes surge, sway, heave and yaw only; each
with its limits and its shaft model's constants (`dynamics`). State = shaft speed Omega_j [rad/s]:
- the demand on `cmd/thrusters` is thrust [N]; a dead band zeroes |demand| < `dead_band`,
  the demand is limited to [thrust_min, thrust_max] (flagged as saturated);
- a local speed loop turns it into a drive voltage: Omega_d = sign(T) sqrt(|T| / K_T) (bollard
  inversion), V = clip((k_q Omega_d|Omega_d| + k_w (Omega_d - Omega)) / k_v, +-V_max);
- the seed's motor: Omega' = k_v V - k_q Omega|Omega|;
- thrust by momentum theory (seed's T = 2 rho A (k1 u + k2 D Omega)(k1 u + k2 D Omega - u)
  expanded), keeping the Omega^2 and u*Omega terms: T = K_T Omega|Omega| + K_a u_a |Omega| with
  K_T = 2 rho A k2^2 D^2, K_a = 2 rho A k2 (2 k1 - 1) D, u_a the water speed along the
  thruster axis.
  The u_a^2 term (a stopped propeller's own drag) is left out: the identified frame drag already
  contains it. Astern (Omega < 0) the thrust is multiplied by `reverse_thrust_ratio`.

Tether (docs/rov.md#tether): the report's 130 m tether, fully paid out, as a straight cable of
length L from its surface end (`tether_surface_north/east`, at the surface) towards the vehicle.
Each element, a fraction s of the way from the surface end, moves with s times the vehicle's
velocity (the line turns about its surface end) through a uniform current; it takes the normal
(cross-flow) drag 1/2 rho C_D d |w_n| w_n of its velocity w_n relative to the water across the
line, and passes the share s of it to the vehicle (a straight line pinned at the surface end):

    F = -1/2 rho C_D d L integral_0^1 s |w_n(s)| w_n(s) ds,   w(s) = s nu - nu_c

(body axes, at the CG: no moment). Closed forms: still water, F = -rho C_D d L |v_n| v_n / 8;
vehicle at rest in a current, F = +rho C_D d L |c_n| c_n / 4. L = 0 switches it off.
"""
import math
from collections import namedtuple

import numpy as np

from ..environment.world import current_ned_at
from ..param_reader import ParamReader
from .base import GRAVITY, CommandField, ParameterError, VesselModel, rotation_ned_from_body
from .jit import njit
from .products import dot3, kinematics, mat3t_vec, mat4_vec
from .thrusters import ThrusterSet

# Drag keys: (axis, name of the positive-velocity direction, name of the negative one)
_DRAG_AXES = (('surge', 'forward', 'backward'), ('sway', 'starboard', 'port'),
              ('heave', 'down', 'up'), ('yaw', 'starboard', 'port'))

# The parameters as the compiled equations take them (SI). drag: (b+, c+, b-, c-) for surge,
# sway, heave, yaw; damping: (b, c) roll then pitch; righting = B BG; inertia: surge, sway,
# heave, roll, pitch, yaw; disturbance n_i: surge, sway, heave, yaw; configuration: T (4x4,
# the thruster set's rows X, Y, Z, N); advance: u_a = advance @ (u_r, v_r, w_r, r); the thrusters'
# constants kt_per_rho ... drive_voltage_max: one per thruster.
RovParams = namedtuple('RovParams', (
    'drag damping net_buoyancy righting drag_centre_height inertia disturbance configuration '
    'advance kt_per_rho ka_per_rho reverse_thrust_ratio dead_band thrust_min thrust_max '
    'motor_kv motor_kq speed_loop_gain drive_voltage_max tether_drag_per_rho tether_surface '
    'tether_nodes tether_weights'))

# Gauss-Legendre rule on [0, 1] for the integral along the tether: exact for the still-water and
# current-only cases (cubic and linear in s), within 1e-3 of the integral otherwise
# (tests/test_rov_tether.py).
_TETHER_NODES, _TETHER_WEIGHTS = np.polynomial.legendre.leggauss(8)
_TETHER_NODES, _TETHER_WEIGHTS = 0.5 * (_TETHER_NODES + 1.0), 0.5 * _TETHER_WEIGHTS
_STILL = (0.0, 0.0, 1.0, 0.0, 1.0, 0.0)     # Environment.current_terms of still water
# RovParams fields of one value per thruster (the RovModel attributes of the same names)
_PER_THRUSTER = ('kt_per_rho', 'ka_per_rho', 'reverse_thrust_ratio', 'dead_band', 'thrust_min',
                 'thrust_max', 'motor_kv', 'motor_kq', 'speed_loop_gain', 'drive_voltage_max')


class RovModel(VesselModel):
    name = 'rov'
    default_dt = 0.01
    # Demands beyond the thrust limits are legal (the model saturates them and reports it); the
    # command range only rejects absurd values.
    command_fields = {'thrusters': CommandField(size=4, low=-1000.0, high=1000.0, default=0.0)}
    extra_state_names = ('shaft_speed_1', 'shaft_speed_2', 'shaft_speed_3', 'shaft_speed_4')

    def __init__(self, params):
        super().__init__(params)
        p = self.param
        self.mass_in_air = p('mass_in_air', 0.0, low_open=True)
        self.inertia = np.array([p(f'inertia_{a}', 0.0, low_open=True)
                                 for a in ('surge', 'sway', 'heave', 'roll', 'pitch', 'yaw')])
        # drag[i] = (b_pos, c_pos, b_neg, c_neg) for surge, sway, heave, yaw
        self.drag = tuple(
            (p(f'drag_{a}_{pos}_linear', 0.0), p(f'drag_{a}_{pos}_quadratic', 0.0),
             p(f'drag_{a}_{neg}_linear', 0.0), p(f'drag_{a}_{neg}_quadratic', 0.0))
            for a, pos, neg in _DRAG_AXES)
        self.damping_roll = (p('damping_roll_linear', 0.0), p('damping_roll_quadratic', 0.0))
        self.damping_pitch = (p('damping_pitch_linear', 0.0), p('damping_pitch_quadratic', 0.0))
        self.net_buoyancy = p('net_buoyancy', -100.0, 100.0)       # B - W [N]
        self.bg = p('buoyancy_centre_height', 0.0, 1.0, low_open=True)
        self.drag_centre_height = p('drag_centre_height', -1.0, 1.0)
        self.disturbance = np.array([p(f'disturbance_{a}', -1000.0, 1000.0)
                                     for a in ('surge', 'sway', 'heave', 'yaw')])
        self._thrusters()
        # tether (docs/rov.md#tether); length 0: no tether
        self.tether_length = p('tether_length', 0.0, 10000.0)
        self.tether_diameter = p('tether_diameter', 0.0, 0.2, low_open=True)
        self.tether_drag_coefficient = p('tether_drag_coefficient', 0.0, 5.0)
        self.tether_surface = (p('tether_surface_north', -1e6, 1e6),
                               p('tether_surface_east', -1e6, 1e6))

        self._weight = self.mass_in_air * GRAVITY
        self._last_t, self._last_env = 0.0, None
        self.kernel_params = tuple(RovParams(
            drag=tuple(v for axis in self.drag for v in axis),
            damping=self.damping_roll + self.damping_pitch,
            net_buoyancy=self.net_buoyancy, righting=self.bg * (self._weight + self.net_buoyancy),
            drag_centre_height=self.drag_centre_height, inertia=tuple(self.inertia.tolist()),
            disturbance=tuple(self.disturbance.tolist()),
            configuration=self.configuration, advance=self._advance,
            **{k: tuple(getattr(self, k).tolist()) for k in _PER_THRUSTER},
            tether_drag_per_rho=0.5 * self.tether_drag_coefficient * self.tether_diameter
            * self.tether_length,
            tether_surface=self.tether_surface, tether_nodes=tuple(_TETHER_NODES.tolist()),
            tether_weights=tuple(_TETHER_WEIGHTS.tolist())))

    def _thrusters(self):
        """The thruster set and each thruster's shaft constants (docs/rov.md#thrusters)."""
        ts = self.thrusters = ThrusterSet(self.params.get('thrusters'))
        names = list(ts.names)
        if len(ts) != 4:
            raise ParameterError('thrusters', names, 'four thrusters (the state holds four shaft '
                                 'speeds)')
        if 3 in ts.rows or 4 in ts.rows:
            raise ParameterError('thrusters', names, 'thrusters whose thrust gives no roll or '
                                 'pitch moment (the model applies it to surge, sway, heave and '
                                 'yaw only)')
        self.thruster_names = names
        self.thrust_min, self.thrust_max = ts.thrust_min, ts.thrust_max
        # tau = [X, Y, Z, N] = configuration @ thrusts
        self.configuration = ts.wrench_matrix[[0, 1, 2, 5]]
        # u_a = advance @ [u_r, v_r, w_r, r]: the water speed along each axis, d . v_r, plus the
        # yaw rate's d . (omega x r_j) = r (r_j x d)_z, the set's N row (the roll and pitch rates'
        # terms are the K and M rows, zero here)
        self._advance = np.hstack([ts.axes, ts.wrench_matrix[5:6].T])
        shafts = [ParamReader(d, f'thrusters.{j}.dynamics') for j, d in enumerate(ts.dynamics)]

        def each(key, **limits):
            return np.array([r.number(key, None, **limits) for r in shafts])
        self.dead_band = np.array([r.number('dead_band', None, 0.0, high)
                                   for r, high in zip(shafts, ts.thrust_max.tolist())])
        diameter = each('propeller_diameter', low=0.0, high=2.0, low_open=True)
        k1 = each('advance_coefficient', low=0.0, high=1.0)
        k2 = each('induced_velocity_coefficient', low=0.0, low_open=True)
        self.reverse_thrust_ratio = each('reverse_thrust_ratio', low=0.0, high=1.0, low_open=True)
        self.motor_kv = each('motor_kv', low=0.0, low_open=True)
        self.motor_kq = each('motor_kq', low=0.0, low_open=True)
        self.speed_loop_gain = each('speed_loop_gain', low=0.0)
        self.drive_voltage_max = each('drive_voltage_max', low=0.0, low_open=True)
        for r in shafts:
            r.finish()
        area = math.pi * diameter ** 2 / 4.0
        self.kt_per_rho = 2.0 * area * (k2 * diameter) ** 2        # K_T / rho
        self.ka_per_rho = 2.0 * area * k2 * (2.0 * k1 - 1.0) * diameter

    # ---- dynamics ---------------------------------------------------------------------------
    def kernel_args(self, cmd, env):
        self._last_env = env
        return (self.kernel_params, np.asarray(cmd['thrusters'], dtype=float),
                env.water_density, env.current_terms)

    def derivatives(self, t, x, cmd, env):
        self._last_t = t
        return super().derivatives(t, x, cmd, env)

    def step(self, t, x, cmd, env, dt):
        self._last_t = t + dt
        return super().step(t, x, cmd, env, dt)

    # ---- outputs ----------------------------------------------------------------------------
    def actuator_state(self, x, cmd):
        """Thrusts produced at state x; the water velocity uses the environment and time of the
        latest derivatives call (the plant integrates before it publishes)."""
        x = np.asarray(x, dtype=float)
        env = self._last_env
        rho, current = (1025.0, _STILL) if env is None else (env.water_density,
                                                             env.current_terms)
        thrust = produced_thrusts(self.kernel_params, x, rho, float(self._last_t), current)
        demand = np.asarray(cmd['thrusters'], dtype=float).tolist()
        return {
            'thruster_names': list(self.thruster_names),
            'thruster_thrust': thrust.tolist(),
            'thruster_shaft_speed': x[12:16].tolist(),
            'thruster_saturated': [d > high or d < low for d, low, high in
                                   zip(demand, self.thrust_min.tolist(),
                                       self.thrust_max.tolist())],
        }


# ---- the equations (compiled) ------------------------------------------------------------------
@njit
def thrusts(params, omega, ur, vr, wr, r, rho):
    """Produced thrusts [N] from the shaft speeds W and the water velocity at the vehicle:
    T = K_T W|W| + K_a u_a |W|, astern times `reverse_thrust_ratio`, u_a the water speed along
    each thruster's axis (docs/rov.md#thrust-and-limits)."""
    P = RovParams(*params)
    ua = mat4_vec(P.advance, ur, vr, wr, r)
    out = np.empty(4)
    for j in range(4):
        w = omega[j]
        aw = abs(w)
        thrust = rho * (P.kt_per_rho[j] * w * aw + P.ka_per_rho[j] * ua[j] * aw)
        out[j] = P.reverse_thrust_ratio[j] * thrust if w < 0.0 else thrust
    return out


@njit
def produced_thrusts(params, x, rho, t, current):
    """Thrusts [N] at state x in the current `current` (Environment.current_terms) at time t."""
    R = rotation_ned_from_body(x[3], x[4], x[5])
    c = current_ned_at(t, current)
    c0, c1, c2 = mat3t_vec(R, c[0], c[1], c[2])
    return thrusts(params, x[12:16], x[6] - c0, x[7] - c1, x[8] - c2, x[11], rho)


@njit
def shaft_accelerations(params, omega, demand, rho):
    """Shaft accelerations [rad/s^2] of the four thrusters (docs/rov.md#thrust-and-limits,
    #shaft-dynamics-and-speed-loop): the demand after the dead band and the thrust limits, its
    bollard inversion W_d = sign(T) sqrt(|T|/K_T), the speed loop
    V = clip((k_q W_d|W_d| + k_w (W_d - W)) / k_v, +-V_max) and the motor W' = k_v V - k_q W|W|."""
    P = RovParams(*params)
    out = np.empty(4)
    for j in range(4):
        d = 0.0 if abs(demand[j]) < P.dead_band[j] else demand[j]
        d = min(max(d, P.thrust_min[j]), P.thrust_max[j])
        kt = P.kt_per_rho[j] * rho * (P.reverse_thrust_ratio[j] if d < 0.0 else 1.0)
        omega_d = np.sign(d) * math.sqrt(abs(d) / kt)
        feed_forward = P.motor_kq[j] * omega_d * abs(omega_d)
        volts = (feed_forward + P.speed_loop_gain[j] * (omega_d - omega[j])) / P.motor_kv[j]
        volts = min(max(volts, -P.drive_voltage_max[j]), P.drive_voltage_max[j])
        out[j] = P.motor_kv[j] * volts - P.motor_kq[j] * omega[j] * abs(omega[j])
    return out


@njit
def tether_force(params, R, position, nu, nu_c, rho):
    """Force [N] of the tether on the vehicle in body axes (docs/rov.md#tether): R the rotation
    NED from body, position NED [m], nu the vehicle's velocity over ground and nu_c the current,
    both in body axes [m/s] (3-tuples)."""
    P = RovParams(*params)
    out = np.zeros(3)
    if P.tether_drag_per_rho == 0.0:
        return out
    s0 = P.tether_surface[0] - position[0]
    s1 = P.tether_surface[1] - position[1]
    s2 = -position[2]
    span = math.sqrt(dot3(s0, s1, s2, s0, s1, s2))
    if span < 1e-9:             # at the surface end: a vertical line
        s0, s1, s2, span = 0.0, 0.0, -1.0, 1.0
    # the line's direction in body axes
    a0, a1, a2 = mat3t_vec(R, s0 / span, s1 / span, s2 / span)
    for k in range(len(P.tether_nodes)):
        s = P.tether_nodes[k]
        # the element's velocity through the water, and its part across the line
        w0, w1, w2 = s * nu[0] - nu_c[0], s * nu[1] - nu_c[1], s * nu[2] - nu_c[2]
        d = dot3(w0, w1, w2, a0, a1, a2)
        n0, n1, n2 = w0 - d * a0, w1 - d * a1, w2 - d * a2
        c = P.tether_weights[k] * s * math.sqrt(dot3(n0, n1, n2, n0, n1, n2))
        out[0] -= c * n0
        out[1] -= c * n1
        out[2] -= c * n2
    return rho * P.tether_drag_per_rho * out


@njit
def rates(t, x, params, demand, rho, current):
    """d x / dt of the ROV (docs/rov.md#per-axis-dynamics)."""
    P = RovParams(*params)
    phi, theta, psi = x[3], x[4], x[5]
    u, v, w, p, q, r = x[6], x[7], x[8], x[9], x[10], x[11]
    omega = x[12:16]
    R = rotation_ned_from_body(phi, theta, psi)
    c_ned = current_ned_at(t, current)
    nc0, nc1, nc2 = mat3t_vec(R, c_ned[0], c_ned[1], c_ned[2])   # the current in body axes
    ur, vr, wr = u - nc0, v - nc1, w - nc2

    f = thrusts(params, omega, ur, vr, wr, r, rho)
    tau = mat4_vec(P.configuration, f[0], f[1], f[2], f[3])
    f_tether = tether_force(params, R, (x[0], x[1], x[2]), (u, v, w), (nc0, nc1, nc2), rho)

    # direction-dependent drag -b_i(s) x_i - c_i(s) x_i|x_i| (docs/rov.md#direction-dependent-drag)
    bu, cu, bub, cub, bv, cv, bvb, cvb, bw, cw, bwb, cwb, br, cr, brb, crb = P.drag
    x_drag = -(bu * ur + cu * ur * ur) if ur >= 0.0 else -(bub * ur - cub * ur * ur)
    y_drag = -(bv * vr + cv * vr * vr) if vr >= 0.0 else -(bvb * vr - cvb * vr * vr)
    z_drag = -(bw * wr + cw * wr * wr) if wr >= 0.0 else -(bwb * wr - cwb * wr * wr)
    n_drag = -(br * r + cr * r * r) if r >= 0.0 else -(brb * r - crb * r * r)

    sphi, cphi = math.sin(phi), math.cos(phi)
    sth, cth = math.sin(theta), math.cos(theta)
    nb = P.net_buoyancy                                 # B - W
    h = P.drag_centre_height
    m_u, m_v, m_w, i_p, i_q, i_r = P.inertia
    n0, n1, n2, n3 = P.disturbance
    bp, cp, bq, cq = P.damping

    # m_i a_i = -b_i x_i - c_i x_i|x_i| + F_i + n_i on the velocities relative to the water,
    # with the weight and buoyancy components g(eta) (docs/rov.md#per-axis-dynamics); roll and
    # pitch with the righting moment B BG and the drag's moment about the CG
    # (docs/rov.md#roll-and-pitch); the tether's pull at the CG (docs/rov.md#tether)
    ur_dot = (x_drag + nb * sth + tau[0] + n0 + f_tether[0]) / m_u
    vr_dot = (y_drag - nb * cth * sphi + tau[1] + n1 + f_tether[1]) / m_v
    wr_dot = (z_drag - nb * cth * cphi + tau[2] + n2 + f_tether[2]) / m_w
    p_dot = (-bp * p - cp * p * abs(p) - P.righting * cth * sphi + h * y_drag) / i_p
    q_dot = (-bq * q - cq * q * abs(q) - P.righting * sth - h * x_drag) / i_q
    r_dot = (n_drag + tau[3] + n3) / i_r

    xdot = np.empty(16)
    xdot[0:6] = kinematics(x[0:6], x[6:12])
    # nu' = nu_r' - omega x nu_c (body components of a steady current turn with the vehicle)
    xdot[6] = ur_dot - (q * nc2 - r * nc1)
    xdot[7] = vr_dot - (r * nc0 - p * nc2)
    xdot[8] = wr_dot - (p * nc1 - q * nc0)
    xdot[9], xdot[10], xdot[11] = p_dot, q_dot, r_dot
    xdot[12:16] = shaft_accelerations(params, omega, demand, rho)
    return xdot


@njit
def step(t, x, dt, params, demand, rho, current):
    """One classical RK4 step of `rates`, the command held."""
    k1 = rates(t, x, params, demand, rho, current)
    k2 = rates(t + 0.5 * dt, x + 0.5 * dt * k1, params, demand, rho, current)
    k3 = rates(t + 0.5 * dt, x + 0.5 * dt * k2, params, demand, rho, current)
    k4 = rates(t + dt, x + dt * k3, params, demand, rho, current)
    return x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


RovModel.kernels = (rates, step)
