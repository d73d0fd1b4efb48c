"""6-DOF submarine of Drurey (1975): Gertler & Hagen (1967) equations with variable ballast.

Equations: docs/submarine.md#equations-of-motion (the thesis appendix, from NSRDC P-433-H-01),
origin at the CG on principal axes, W = B with the CB above the CG, primed (nondimensional)
coefficients with explicit (rho/2) l^n factors, eta = u_c/u propulsion. The acceleration terms
form a constant 6x6 matrix, solved for by LU (LAPACK gesv, replacing the thesis's Cramer's rule);
everything else is on the right-hand side. Coefficients, provenance: params/submarine.yaml.
The equations are compiled (models/jit.py).

Variable ballast (docs/submarine.md#variable-ballast): three tanks on the body x-axis (auxiliary
at the CG, forward and after trim) whose water acts only as weight at the tank position; m and I
stay constant. One fixed-rate pump with the four BallastCommand line-ups; negative contents are
allowed (as in the thesis).

Extra states: the three surface angles in the ROS sign convention of ControlSurfaces.msg, then the
tank water masses [kg]. `_internal_surfaces` is the one place where the ROS convention becomes
the model's.
"""
import math
from collections import namedtuple

import numpy as np

from ..environment.kernels import current_ned_at
from .base import CommandField, VesselModel
from .equations import GRAVITY, first_order_rate_limited, rotation_ned_from_body
from ..parameters import ParameterError, ParamReader
from .jit import njit
from .products import kinematics

# Primed coefficients of the appendix equations, by equation
# (docs/submarine.md#hydrodynamic-coefficients).
# '|x|' is an absolute value, 'd' a control surface (ds stern, db fairwater, dr rudder),
# '_eta' a term multiplied by (eta - 1), '*' the zero-angle asymmetry force/moment.
COEFFICIENTS = (
    'Xqq Xrr Xrp Xudot Xvr Xwq Xuu Xvv Xww Xdrdr Xdsds Xdbdb Xvv_eta Xww_eta Xdsds_eta Xdrdr_eta '
    'Yrdot Ypdot Ypq Yp|p| Yvdot Ywp Yv|r| Yr Y|r|dr Yp Yr_eta Y* Yv Yv|v| Ydr Ydr_eta Yv_eta '
    'Yv|v|_eta Ywv '
    'Zqdot Zrr Zrp Zwdot Zvr Zvp Zq Z|q|ds Zw|q| Zq_eta Z* Zw Zw|w| Z|w| Zww Zvv Zds Zdb Zw_eta '
    'Zw|w|_eta Zds_eta '
    'Kpdot Kqr Krdot Kp|p| Kp Kr Kvdot Kwp K* Kv Kv|v| Kvw Kdr '
    'Mqdot Mrr Mrp Mq M|q|ds M|w|q Mwdot Mvr Mvp Mq_eta M* Mw Mw|w| M|w| Mww Mvv Mds Mdb Mw_eta '
    'Mw|w|_eta Mds_eta '
    'Nrdot Npq Npdot Nr N|r|dr N|v|r Np Nvdot Nwp Nr_eta N* Nv Nv|v| Ndr Ndr_eta Nv_eta Nv|v|_eta '
    'Nwv'
).split()

TANK_NAMES = ('auxiliary', 'forward_trim', 'after_trim')
SURFACES = ('stern_planes', 'fairwater_planes', 'rudder')

# BallastCommand line-ups -> (source tank index or None for the sea, destination index or None)
PUMP_OFF, AUX_TO_SEA, SEA_TO_AUX, FORWARD_TO_AFT, AFT_TO_FORWARD = range(5)
# diagnostic_msgs/DiagnosticStatus.WARN as rclpy spells it (a byte): the plant compares levels with
# the message constants
WARN = b'\x01'
LINEUPS = {PUMP_OFF: None, AUX_TO_SEA: (0, None), SEA_TO_AUX: (None, 0),
           FORWARD_TO_AFT: (1, 2), AFT_TO_FORWARD: (2, 1)}


def safe_name(name):
    return name.replace('|', 'a').replace('*', 'star')


# The primed coefficients by identifier-safe name (e.g. Yv|v| -> Yvava, Z* -> Zstar).
Coefficients = namedtuple('Coefficients', [safe_name(n) for n in COEFFICIENTS])


class SubmarineModel(VesselModel):
    name = 'submarine'
    default_dt = 0.02
    extra_state_names = SURFACES + tuple('tank_' + n for n in TANK_NAMES)

    def __init__(self, params):
        super().__init__(params)
        p = self.param
        self.length = p('length', 1.0, 1000.0)
        self.rho = p('water_density', 900.0, 1100.0)
        self.g = p('gravity', 9.0, 10.5) if 'gravity' in self.params else GRAVITY
        self.m_prime = p('m_prime', 0.0, 1.0, low_open=True)
        inertia = [p(k, 0.0, 1.0, low_open=True) for k in ('Ix_prime', 'Iy_prime', 'Iz_prime')]
        self.zB_prime = p('zB_prime', -0.2, 0.0, low_open=False)
        self.coef_table = self._coefficient_table()
        self.c = Coefficients(**{safe_name(k): v for k, v in self.coef_table.items()})
        self.prop_breaks, self.prop_sets = self._propulsion()
        self.tank_x = self._tank_positions()
        self.pump_rate = p('pump_rate', 0.0, 1.0e6, low_open=True) / self.g   # weight -> kg/s
        self.surface_limits = {}
        for s in SURFACES:
            cfg = self.params.get(s)
            if not isinstance(cfg, dict):
                raise ParameterError(s, cfg, 'a mapping with limit, rate, time_constant')
            surface = ParamReader(cfg, s)
            self.surface_limits[s] = (
                surface.number('limit', None, 0.0, math.pi / 2, low_open=True),
                surface.number('rate', None, 0.0, 10.0, low_open=True),
                surface.number('time_constant', None, 0.0, 10.0, low_open=True))
        self.design_speed = p('design_speed', 0.1, 30.0)
        self.eta_min_speed = p('eta_min_speed', 0.01, 5.0)

        length, h = self.length, 0.5 * self.rho
        self.hl = [h * length ** n for n in range(6)]      # (rho/2) l^n
        self.mass = self.m_prime * self.hl[3]
        self.Ix, self.Iy, self.Iz = (i * self.hl[5] for i in inertia)
        self.zB = self.zB_prime * length                   # CB relative to CG, + down
        self.buoyancy = self.mass * self.g                 # W = B (neutral)
        self.mass_matrix = self._mass_matrix()

        self.command_fields = {
            'stern_planes': CommandField(1, -self.surface_limits['stern_planes'][0],
                                         self.surface_limits['stern_planes'][0]),
            'fairwater_planes': CommandField(1, -self.surface_limits['fairwater_planes'][0],
                                             self.surface_limits['fairwater_planes'][0]),
            'rudder': CommandField(1, -self.surface_limits['rudder'][0],
                                   self.surface_limits['rudder'][0]),
            'pump_lineup': CommandField(1, 0, 4, 0, integer=True),
            'pump_rate': CommandField(1, 0.0, 1.0, 1.0),
            'speed': CommandField(1, 0.0, 3.0 * self.design_speed, self.design_speed),
        }
        self.kernel_params = tuple(SubmarineParams(
            c=tuple(self.c), hl=tuple(self.hl), mass=self.mass, Ix=self.Ix, Iy=self.Iy,
            Iz=self.Iz, zBB=self.zB * self.buoyancy, g=self.g, tank_x=tuple(self.tank_x.tolist()),
            prop_breaks=tuple(self.prop_breaks), prop_sets=tuple(self.prop_sets),
            eta_min_speed=self.eta_min_speed,
            surface_limits=tuple(self.surface_limits[s] for s in SURFACES)))

    # ---- parameters -------------------------------------------------------------------------
    def _coefficient_table(self):
        table = self.params.get('coefficients')
        if not isinstance(table, dict):
            raise ParameterError('coefficients', table, 'a mapping of primed coefficients')
        unknown = sorted(set(table) - set(COEFFICIENTS))
        if unknown:
            raise ParameterError('coefficients.' + unknown[0], table[unknown[0]],
                                 'one of the appendix coefficients'
                                 ' (docs/submarine.md#hydrodynamic-coefficients)')
        # added mass/inertia must add (<= 0), or M can lose definiteness
        added = ('Xudot', 'Yvdot', 'Zwdot', 'Kpdot', 'Mqdot', 'Nrdot')
        coefficients = ParamReader(table, 'coefficients')
        return {name: coefficients.number(name, None, -10, 0 if name in added else 10)
                for name in COEFFICIENTS}

    def _propulsion(self):
        prop = self.params.get('propulsion')
        if not isinstance(prop, dict):
            raise ParameterError('propulsion', prop, 'a mapping with breakpoints and sets')
        breaks = ParamReader(prop, 'propulsion').vector('breakpoints', 3, None)
        sets = prop.get('sets')
        if list(breaks) != sorted(breaks):
            raise ParameterError('propulsion.breakpoints', breaks.tolist(),
                                 'three increasing numbers k1..k3')
        if not isinstance(sets, list) or len(sets) != 4 or any(
                not isinstance(s, list) or len(s) != 3 or
                any(not isinstance(v, (int, float)) or not math.isfinite(v) for v in s)
                for s in sets):
            raise ParameterError('propulsion.sets', sets, 'four [a1, a2, a3] triples (a..d)')
        return breaks.tolist(), [tuple(float(v) for v in s) for s in sets]

    def _tank_positions(self):
        xs = ParamReader(self.params).vector('tank_x_prime', 3, None)
        if np.any(np.abs(xs) > 0.5):
            raise ParameterError('tank_x_prime', xs.tolist(), 'three numbers in [-0.5, 0.5] (x/l)')
        return xs * self.length

    def _mass_matrix(self):
        c, hl, m = self.c, self.hl, self.mass
        return np.array([
            [m - hl[3] * c.Xudot, 0, 0, 0, 0, 0],
            [0, m - hl[3] * c.Yvdot, 0, -hl[4] * c.Ypdot, 0, -hl[4] * c.Yrdot],
            [0, 0, m - hl[3] * c.Zwdot, 0, -hl[4] * c.Zqdot, 0],
            [0, -hl[4] * c.Kvdot, 0, self.Ix - hl[5] * c.Kpdot, 0, -hl[5] * c.Krdot],
            [0, 0, -hl[4] * c.Mwdot, 0, self.Iy - hl[5] * c.Mqdot, 0],
            [0, -hl[4] * c.Nvdot, 0, -hl[5] * c.Npdot, 0, self.Iz - hl[5] * c.Nrdot],
        ], dtype=float)

    # ---- state ------------------------------------------------------------------------------
    def safe_command(self, cmd):
        """Stale commands: planes and rudder neutral, pump off, the ordered speed kept."""
        safe = self.default_command()
        safe['speed'] = np.array(cmd['speed'], float)
        return safe

    def initial_state(self, initial=None):
        initial = dict(initial or {})
        initial.setdefault('u', self.design_speed)
        return super().initial_state(initial)

    @staticmethod
    def _internal_surfaces(x):
        """(delta_s, delta_b, delta_r) in the model's G&H convention from the ROS-convention states.
        Planes: both conventions are trailing edge down = upward force (Z'ds, Z'db < 0). Rudder: ROS
        positive turns the bow to starboard; G&H/NPS-set positive rudder gives N'dr dr < 0 (bow to
        port), so the sign flips."""
        return x[12], x[13], -x[14]

    def tank_weights(self, x):
        return x[15:18] * self.g

    def forces(self, nu_r, euler, surfaces, u_c, tank_weight):
        """Right-hand side I(t) of M_acc nu_dot = I(t): every non-acceleration term, SI."""
        return np.array(forces(self.kernel_params, *nu_r, euler[0], euler[1], *surfaces, u_c,
                               *tank_weight))

    def kernel_args(self, cmd, env):
        orders = tuple(float(cmd[s][0]) for s in SURFACES)
        return (self.kernel_params, self.mass_matrix, orders, float(cmd['speed'][0]),
                tuple(self.tank_flows(cmd).tolist()), env.current_terms)

    def tank_flows(self, cmd):
        """d(tank water mass)/dt [kg/s] for the ordered line-up."""
        flows = np.zeros(3)
        lineup = LINEUPS.get(int(round(float(cmd['pump_lineup'][0]))))
        if lineup is None:
            return flows
        rate = self.pump_rate * float(np.clip(cmd['pump_rate'][0], 0.0, 1.0))
        source, dest = lineup
        if source is not None:
            flows[source] -= rate
        if dest is not None:
            flows[dest] += rate
        return flows

    # ---- outputs ----------------------------------------------------------------------------
    def actuator_state(self, t, x, cmd, env):
        flows = self.tank_flows(cmd)
        return {
            'surfaces': {'stern_planes': float(x[12]), 'fairwater_planes': float(x[13]),
                         'rudder': float(x[14])},
            'tank_names': list(TANK_NAMES),
            'tank_water_mass': [float(v) for v in x[15:18]],
            'pump_lineup': int(round(float(cmd['pump_lineup'][0]))),
            'pump_flow': float(np.max(np.abs(flows))),
        }

    def events(self, t, x, env):
        out = []
        if x[2] < 0.0:
            out.append((WARN, 'broached', f'depth {x[2]:.1f} m: the boat is above the surface'))
        if abs(x[4]) > math.radians(45.0):
            out.append((WARN, 'large pitch', f'pitch {math.degrees(x[4]):.1f} deg'))
        return out

    # ---- trimmed condition (used by scenarios and tests) -------------------------------------
    def trim_ballast(self, speed=None):
        """Tank contents [kg] that cancel the asymmetry force Z'* and moment M'* at `speed` with
        level, zero-plane flight: auxiliary takes the weight, the trim tanks the moment."""
        U = self.design_speed if speed is None else speed
        weight = -self.c.Zstar * self.hl[2] * U * U
        moment = self.c.Mstar * self.hl[3] * U * U          # needs -sum(W x) = -moment
        xf, xa = self.tank_x[1], self.tank_x[2]
        w_f = moment / (xf - xa)
        return np.array([weight, w_f, -w_f]) / self.g


# The parameters as the compiled equations take them (SI): c the primed coefficients
# (Coefficients order), hl[n] = (rho/2) l^n, zBB = z_B B, tank_x the tank positions [m],
# prop_breaks/prop_sets the propulsion regimes, surface_limits (limit, rate, time constant)
# per surface in SURFACES order.
SubmarineParams = namedtuple('SubmarineParams', (
    'c hl mass Ix Iy Iz zBB g tank_x prop_breaks prop_sets eta_min_speed surface_limits'))


# ---- the equations (compiled) ------------------------------------------------------------------
@njit
def thrust(params, u, u_c, eta):
    """Propulsion X [N] (docs/submarine.md#propulsion): h l^2 u^2 (a1 + a2 eta + a3 eta^2)
    with the coefficient set of eta's regime, written without dividing by u."""
    p = SubmarineParams(*params)
    k1, k2, k3 = p.prop_breaks
    regime = 0 if eta < k1 else 1 if eta < k2 else 2 if eta < k3 else 3
    a1, a2, a3 = p.prop_sets[regime]
    return p.hl[2] * (a1 * u * u + a2 * u * u_c + a3 * u_c * u_c)


@njit
def forces(params, u, v, w, p, q, r, phi, theta, ds, db, dr, u_c, w_aux, w_fwd, w_aft):
    """Right-hand side I(t) of M_acc nu_dot = I(t) (docs/submarine.md#hydrodynamic-force-terms,
    #hydrostatics-and-ballast-weight, #propulsion): every non-acceleration term of the six
    appendix equations, SI; nu the velocities relative to the water, surfaces in the G&H sign,
    tank weights [N]."""
    P = SubmarineParams(*params)
    c, hl = Coefficients(*P.c), P.hl
    sphi, cphi = math.sin(phi), math.cos(phi)
    sth, cth = math.sin(theta), math.cos(theta)
    R = math.sqrt(v * v + w * w)
    eta = u_c / max(u, P.eta_min_speed)
    e1 = eta - 1.0
    uu = u * u
    sv = math.copysign(1.0, v) if v != 0.0 else 0.0
    sw = math.copysign(1.0, w) if w != 0.0 else 0.0
    Wt = w_aux + w_fwd + w_aft
    Wx = w_aux * P.tank_x[0] + w_fwd * P.tank_x[1] + w_aft * P.tank_x[2]
    m, zBB = P.mass, P.zBB

    X = (hl[4] * (c.Xqq * q * q + c.Xrr * r * r + c.Xrp * r * p)
         + hl[3] * (c.Xvr * v * r + c.Xwq * w * q)
         + hl[2] * (c.Xuu * uu + c.Xvv * v * v + c.Xww * w * w)
         + hl[2] * uu * (c.Xdrdr * dr * dr + c.Xdsds * ds * ds + c.Xdbdb * db * db)
         + hl[2] * e1 * (c.Xvv_eta * v * v + c.Xww_eta * w * w
                         + uu * (c.Xdsds_eta * ds * ds + c.Xdrdr_eta * dr * dr))
         - Wt * sth + thrust(params, u, u_c, eta)
         + m * (v * r - w * q))
    Y = (hl[4] * (c.Ypq * p * q + c.Ypapa * p * abs(p))
         + hl[3] * (c.Ywp * w * p + c.Yvara * sv * R * abs(r) + c.Yr * u * r
                    + c.Yaradr * u * abs(r) * dr + c.Yp * u * p + c.Yr_eta * e1 * u * r)
         + hl[2] * (c.Ystar * uu + c.Yv * u * v + c.Yvava * v * R + c.Ywv * w * v
                    + e1 * (c.Yv_eta * u * v + c.Yvava_eta * v * R))
         + hl[2] * uu * (c.Ydr * dr + c.Ydr_eta * e1 * dr)
         + Wt * cth * sphi + m * (w * p - u * r))
    Z = (hl[4] * (c.Zrr * r * r + c.Zrp * r * p)
         + hl[3] * (c.Zvr * v * r + c.Zvp * v * p + c.Zq * u * q + c.Zaqads * u * abs(q) * ds
                    + c.Zwaqa * sw * R * abs(q) + c.Zq_eta * e1 * u * q)
         + hl[2] * (c.Zstar * uu + c.Zw * u * w + c.Zwawa * w * R + c.Zawa * u * abs(w)
                    + c.Zww * abs(w * R) + c.Zvv * v * v
                    + e1 * (c.Zw_eta * u * w + c.Zwawa_eta * w * R))
         + hl[2] * uu * (c.Zds * ds + c.Zdb * db + c.Zds_eta * e1 * ds)
         + Wt * cth * cphi + m * (u * q - v * p))
    K = (hl[5] * (c.Kqr * q * r + c.Kpapa * p * abs(p))
         + hl[4] * (c.Kp * u * p + c.Kr * u * r + c.Kwp * w * p)
         + hl[3] * (c.Kstar * uu + c.Kv * u * v + c.Kvava * v * R + c.Kvw * v * w
                    + uu * c.Kdr * dr)
         + zBB * sphi * cth - (P.Iz - P.Iy) * q * r)
    M = (hl[5] * (c.Mrr * r * r + c.Mrp * r * p)
         + hl[4] * (c.Mq * u * q + c.Maqads * u * abs(q) * ds + c.Mawaq * R * q
                    + c.Mvr * v * r + c.Mvp * v * p + c.Mq_eta * e1 * u * q)
         + hl[3] * (c.Mstar * uu + c.Mw * u * w + c.Mwawa * w * R + c.Mawa * u * abs(w)
                    + c.Mww * abs(w * R) + c.Mvv * v * v
                    + e1 * (c.Mw_eta * u * w + c.Mwawa_eta * w * R))
         + hl[3] * uu * (c.Mds * ds + c.Mdb * db + c.Mds_eta * e1 * ds)
         + zBB * sth - Wx * cth * cphi - (P.Ix - P.Iz) * r * p)
    N = (hl[5] * c.Npq * p * q
         + hl[4] * (c.Nr * u * r + c.Naradr * u * abs(r) * dr + c.Navar * R * r + c.Np * u * p
                    + c.Nwp * w * p + c.Nr_eta * e1 * u * r)
         + hl[3] * (c.Nstar * uu + c.Nv * u * v + c.Nvava * v * R + c.Nwv * w * v
                    + e1 * (c.Nv_eta * u * v + c.Nvava_eta * v * R))
         + hl[3] * uu * (c.Ndr * dr + c.Ndr_eta * e1 * dr)
         + Wx * cth * sphi - (P.Iy - P.Ix) * p * q)
    return X, Y, Z, K, M, N


@njit
def rates(t, x, params, mass_matrix, orders, u_c, flows, current):
    """d x / dt of the submarine; orders = surface orders (ROS sign), u_c the ordered speed,
    flows the tank flows [kg/s] (tank_flows)."""
    P = SubmarineParams(*params)
    eta, nu = x[0:6], x[6:12]
    R = rotation_ned_from_body(eta[3], eta[4], eta[5])
    current_body = R.T @ current_ned_at(t, current)
    nu_r = nu.copy()
    nu_r[0:3] -= current_body
    u, v, w, p, q, r = nu_r
    # surfaces in the G&H sign (_internal_surfaces): the rudder flips
    rhs = forces(params, u, v, w, p, q, r, eta[3], eta[4], x[12], x[13], -x[14], u_c,
                 x[15] * P.g, x[16] * P.g, x[17] * P.g)
    nu_dot = np.linalg.solve(mass_matrix, np.array(rhs))
    # nu_r_dot is solved for; a steady current seen from rotating axes adds -omega x v_c
    if current_body.any():
        nu_dot[0:3] -= np.cross(nu[3:6], current_body)

    xdot = np.zeros(18)
    xdot[0:6] = kinematics(eta, nu)
    xdot[6:12] = nu_dot
    for i in range(3):
        limit, rate, tau = P.surface_limits[i]
        order = min(max(orders[i], -limit), limit)
        xdot[12 + i] = first_order_rate_limited(x[12 + i], order, tau, rate)
    xdot[15], xdot[16], xdot[17] = flows
    return xdot


@njit
def step(t, x, dt, params, mass_matrix, orders, u_c, flows, current):
    """One classical RK4 step of `rates`, the command held."""
    a = (params, mass_matrix, orders, u_c, flows, current)
    k1 = rates(t, x, *a)
    k2 = rates(t + 0.5 * dt, x + 0.5 * dt * k1, *a)
    k3 = rates(t + 0.5 * dt, x + 0.5 * dt * k2, *a)
    k4 = rates(t + dt, x + dt * k3, *a)
    return x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


SubmarineModel.kernels = (rates, step)
