"""Container ship "Abel Tasman" (TNO report, docs/ship.md#equations-of-motion): surge, sway and
yaw with hull polynomial, four-quadrant propeller, rudder in the slipstream, servo-valve
steering gear, steam turbine and shaft, wind over the windage area, uniform current.

The report writes the equations in velocities relative to the water, normalised by 1/2 rho L T u^2
(forces) and 1/2 rho L^2 T u^2 (moment), with the B/C table printed x10^3. Here they are used in
dimensional form; the state keeps the over-ground body velocity of the common layout and the
relative one is formed inside. Internally the rudder angle has the report's sign (positive to
port, turns the ship to port); the command field 'rudder' and the published angle use the ROS
sign of ControlSurfaces.msg (positive turns the bow to starboard): `_report_from_ros` is the one
conversion. Heave, roll and pitch derivatives stay zero. No ROS imports.
"""
import math
from collections import namedtuple

import numpy as np

from ..environment.kernels import current_ned_at
from .base import CommandField, VesselModel
from ..parameters import ParameterError
from .jit import njit
from .propeller_4q import FourQuadrantPropeller, thrust_torque
from .ship_parts import make_rudder_section, make_windage, section_coefficients, \
    steering_gear_rates, turbine_torque, windage_forces

TWO_PI = 2.0 * math.pi
_DELTA_MAX = math.radians(35.0)


def _report_from_ros(angle):
    """ROS rudder sign (positive bow to starboard) <-> the report's (positive to port)."""
    return -angle


class ShipModel(VesselModel):
    name = 'ship'
    default_dt = 0.05      # the 0.2 s steering-valve lag needs dt <= 0.05 s with RK4
    extra_state_names = ('rudder_port', 'rudder_valve', 'steam', 'shaft_speed')
    # rudder_port [rad] report sign; rudder_valve [-1, 1]; steam fraction c [-1, 1];
    # shaft_speed [rad/s]
    command_fields = {
        'rudder': CommandField(1, -_DELTA_MAX, _DELTA_MAX),
        'engine_order': CommandField(1, -1.0, 1.0),
    }

    def __init__(self, params):
        super().__init__(params)
        p = self.param
        self.L = p('length', 1.0)
        self.B = p('breadth', 0.1)
        self.T = p('draught', 0.1)
        self.cb = p('block_coefficient', 0.1, 1.0)
        self.rho = p('water_density', 900.0, 1100.0)
        self.mass = self.rho * self.cb * self.L * self.B * self.T          # report eq. 4
        self.iz = self.mass * (p('gyration_ratio_z', 0.05, 0.5) * self.L) ** 2
        self.q = 0.5 * self.rho * self.L * self.T                          # normaliser / u^2
        m_prime = self.mass / (self.q * self.L)                            # = 2 B C_B / L
        mu_prime = self.iz / (self.q * self.L ** 3)
        self._hull_params(m_prime, mu_prime)
        self.u_min = p('low_speed_limit', 0.0, 5.0, low_open=True)
        # astern resistance (docs/ship.md#astern-resistance): form drag on B T plus ITTC-57
        # friction on the Denny-Mumford wetted surface S = 1.7 T L + C_B L B (= 1.7 T L + V/T)
        self.astern_form_area = p('astern_form_drag_coefficient', 0.0, 2.0) * self.B * self.T
        self.wetted_surface = self.L * (1.7 * self.T + self.cb * self.B)
        self.nu_water = p('water_kinematic_viscosity', 0.0, 1e-5, low_open=True)
        # propeller and hull interaction
        self.D = p('propeller_diameter', 0.1)
        self.w = p('wake_fraction', 0.0, 0.9)
        self.t_ded = p('thrust_deduction', 0.0, 0.9)
        self.prop = FourQuadrantPropeller(self.D, p('propeller_pitch_ratio', 0.5, 1.4),
                                          p('propeller_area_ratio', 0.3, 1.05),
                                          p('propeller_blades', 2, 7))
        # rudder
        self.S_R = p('rudder_area', 0.0, low_open=True)
        self.l_R = p('rudder_lever', 0.0, self.L)
        self.section = make_rudder_section(
            p('rudder_cl_max', 0.1, 2.0), p('rudder_stall_angle', 0.05, 0.8),
            p('rudder_stall_blend', 0.0, 0.5, low_open=True), p('rudder_cn_max', 0.5, 2.0),
            p('rudder_cd0', 0.0, 0.2), p('rudder_aspect_ratio', 0.1, 10.0),
            p('rudder_oswald_efficiency', 0.1, 1.0))
        # steering gear
        self.band = p('steering_band', 0.0, 0.5, low_open=True)
        self.valve_lag = p('steering_valve_lag', 0.0, 5.0, low_open=True)
        self.valve_rate = p('steering_valve_rate_limit', 0.0, 100.0, low_open=True)
        self.rudder_rate = p('rudder_rate_max', 0.0, 1.0, low_open=True)
        self.delta_max = p('rudder_angle_max', 0.0, _DELTA_MAX, low_open=True)
        # turbine, shaft, steam servo
        self.ahead = (p('turbine_torque_max_ahead', 0.0, low_open=True),
                      p('turbine_speed_max_ahead', 0.0, low_open=True) / TWO_PI,
                      p('turbine_slope_ahead', 0.0, 5.0))
        self.astern = (p('turbine_torque_max_astern', 0.0, low_open=True),
                       p('turbine_speed_max_astern', 0.0, low_open=True) / TWO_PI,
                       p('turbine_slope_astern', 0.0, 5.0))
        self.k_friction = p('shaft_friction_coefficient', 0.0)
        self.ip = p('shaft_inertia', 0.0, low_open=True)
        self.steam_tau = p('steam_time_constant', 0.0, low_open=True)
        self.steam_rate = p('steam_rate_limit', 0.0, low_open=True)
        # wind
        self.windage = make_windage(p('wind_cd_transverse', 0.0), p('wind_cd_longitudinal', 0.0),
                               p('wind_cross_force_parameter', 0.0, 1.0),
                               p('frontal_windage_area', 0.0, low_open=True),
                               p('lateral_windage_area', 0.0, low_open=True), self.L,
                               p('windage_centroid_x', -self.L, self.L))
        self.kernel_params = tuple(ShipParams(
            L=self.L, q=self.q, mass=self.mass, A=tuple(self.A), Bc=tuple(self.Bc),
            Cc=tuple(self.Cc), M_inv=self.M_inv,
            u_min=self.u_min, astern_form_area=self.astern_form_area,
            wetted_surface=self.wetted_surface, nu_water=self.nu_water, rho=self.rho, D=self.D,
            w=self.w, t_ded=self.t_ded,
            propeller=self.prop.terms, S_R=self.S_R, l_R=self.l_R, section=tuple(self.section),
            band=self.band, valve_lag=self.valve_lag, valve_rate=self.valve_rate,
            rudder_rate=self.rudder_rate, delta_max=self.delta_max, ahead=self.ahead,
            astern=self.astern, k_friction=self.k_friction, ip=self.ip,
            steam_tau=self.steam_tau, steam_rate=self.steam_rate, windage=tuple(self.windage)))

    def _hull_params(self, m_prime, mu_prime):
        """A coefficients as printed; B and C from the x10^3 table (the report's section 3.2,
        docs/ship.md#normalisation)."""
        s = self.param('table_scale', 0.0, low_open=True)
        tb = {k: self.param(k) * s for k in (
            'm_minus_B1', 'B2', 'B3', 'B4', 'B5_minus_m', 'B6', 'B7', 'B8',
            'mu_minus_C1', 'C2', 'C3', 'C4', 'C5', 'C6', 'C7', 'C8')}
        self.A = [self.param(k) for k in ('A1', 'A2', 'A3', 'A4', 'A5')]
        if self.A[1] >= 0.0:
            raise ParameterError('A2', self.A[1], '< 0 (resistance)')
        if self.A[0] >= m_prime:
            raise ParameterError('A1', self.A[0], f'< m\' = {m_prime:.5f}')
        b1 = m_prime - tb['m_minus_B1']
        c1 = mu_prime - tb['mu_minus_C1']
        if tb['m_minus_B1'] <= 0.0:
            raise ParameterError('m_minus_B1', tb['m_minus_B1'] / s, '> 0')
        if tb['mu_minus_C1'] <= 0.0:
            raise ParameterError('mu_minus_C1', tb['mu_minus_C1'] / s, '> 0')
        self.Bc = [b1, tb['B2'], tb['B3'], tb['B4'], tb['B5_minus_m'] + m_prime, tb['B6'],
                   tb['B7'], tb['B8']]
        self.Cc = [c1, tb['C2'], tb['C3'], tb['C4'], tb['C5'], tb['C6'], tb['C7'], tb['C8']]
        q, L = self.q, self.L
        M = np.array([[self.mass - self.A[0] * q * L, 0.0, 0.0],
                      [0.0, self.mass - b1 * q * L, -tb['B2'] * q * L * L],
                      [0.0, -tb['C2'] * q * L * L, self.iz - c1 * q * L ** 3]])
        self.M_inv = np.linalg.inv(M)

    # ---- force components (all with velocities relative to the water) ----------------------
    def hull_forces(self, ur, vr, r):
        return hull_forces(self.kernel_params, ur, vr, r)

    def propeller(self, ur, n):
        """Thrust [N], load torque [N m], surge force [N] at relative surge ur, n [rev/s]."""
        return propeller(self.kernel_params, ur, n)

    def rudder_forces(self, ur, vr, r, delta, thrust):
        return rudder_forces(self.kernel_params, ur, vr, r, delta, thrust)

    def shaft_torques(self, steam, n, load_torque):
        """Turbine, friction and propeller torque [N m]; n in rev/s."""
        return shaft_torques(self.kernel_params, steam, n, load_torque)

    # ---- dynamics -------------------------------------------------------------------------
    def kernel_args(self, cmd, env):
        wind_n, wind_e = env.wind_ne(0.0)
        return (self.kernel_params, _report_from_ros(float(cmd['rudder'][0])),
                float(cmd['engine_order'][0]), env.current_terms, wind_n, wind_e,
                env.air_density)

    def post_step(self, x):
        x = super().post_step(x)
        x[12] = min(max(x[12], -self.delta_max), self.delta_max)
        x[13] = min(max(x[13], -1.0), 1.0)
        return x

    # ---- trim and outputs -----------------------------------------------------------------
    def steady_state(self, u, air_density=1.225):
        """Straight run at speed u [m/s] through calm water and still air, rudder amidships:
        (shaft speed [rad/s], steam fraction). Raises ParameterError when out of reach."""
        from scipy.optimize import brentq
        x_air = windage_forces(tuple(self.windage), -u, 0.0, air_density)[0]

        def surge(n):
            thrust, _, xp = self.propeller(u, n)
            return self.hull_forces(u, 0.0, 0.0)[0] + xp + x_air + \
                self.rudder_forces(u, 0.0, 0.0, 0.0, thrust)[0]
        if u == 0.0:
            return 0.0, 0.0
        n_hi = 3.0 * self.ahead[1]
        if u < 0.0 or surge(n_hi) < 0.0:
            raise ParameterError('initial.u', u, '[0, speed reachable ahead]')
        n = brentq(surge, 0.0, n_hi, xtol=1e-10)
        q_t_unit = turbine_torque(1.0, n, self.ahead, self.astern)
        _, q_prop, _ = self.propeller(u, n)
        steam = (q_prop + self.k_friction * n * n) / q_t_unit
        if steam > 1.0:
            raise ParameterError('initial.u', u, f'a speed the turbine reaches (needs c = '
                                 f'{steam:.3f} > 1)')
        return n * TWO_PI, steam

    def safe_command(self, cmd):
        """Stale commands: rudder midships, the engine order in force kept (a sudden stop or
        reversal is no safer for a ship under way than holding her speed)."""
        return {'rudder': np.zeros(1), 'engine_order': np.array(cmd['engine_order'], float)}

    def initial_state(self, initial=None):
        """As the base class; with a speed u and neither shaft_speed nor steam given, the
        engine starts trimmed for a straight calm-water run at u."""
        initial = dict(initial or {})
        if 'u' in initial and 'shaft_speed' not in initial and 'steam' not in initial:
            initial['shaft_speed'], initial['steam'] = self.steady_state(float(initial['u']))
        return super().initial_state(initial)

    def initial_command(self, x):
        """Until a first engine order arrives, the engine holds the steam it starts with."""
        return dict(self.default_command(), engine_order=np.array([float(x[14])]))

    def loads(self, t, x, env):
        """Named force components and shaft quantities at a state (for tests and plots)."""
        psi, u, v, r = x[5], x[6], x[7], x[11]
        n = x[15] / TWO_PI
        cur = env.current_ned(t, x[0:3])
        c, s = math.cos(psi), math.sin(psi)
        ur, vr = u - (c * cur[0] + s * cur[1]), v - (-s * cur[0] + c * cur[1])
        thrust, q_prop, xp = self.propeller(ur, n)
        wind = env.wind_ned(t)
        return {
            'hull': self.hull_forces(ur, vr, r), 'propeller_surge': xp, 'thrust': thrust,
            'rudder': self.rudder_forces(ur, vr, r, x[12], thrust),
            'wind': windage_forces(tuple(self.windage), c * wind[0] + s * wind[1] - u,
                                   -s * wind[0] + c * wind[1] - v, env.air_density),
            'propeller_torque': q_prop, 'delivered_power': q_prop * x[15],
            'turbine_torque': turbine_torque(x[14], n, self.ahead, self.astern),
        }

    def truth_extra(self, t, x, xdot, env):
        return {'rudder': _report_from_ros(x[12]), 'shaft_speed': x[15]}

    def actuator_state(self, t, x, cmd, env):
        thrust, _, _ = self.propeller(x[6], x[15] / TWO_PI)
        return {'surfaces': {'rudder': _report_from_ros(float(x[12]))},
                'shaft_speed': float(x[15]), 'engine_order': float(x[14]),
                'propeller_thrust': float(thrust)}


# The parameters as the compiled equations take them (SI; report sign of the rudder):
# A, Bc, Cc the hull coefficients (A1..A5, B1..B8, C1..C8 with m', mu' folded in), M_inv the
# inverse of the surge/sway/yaw mass matrix, q = rho L T / 2, propeller/section/windage the
# parts' tuples (propeller_4q, ship_parts), ahead/astern the turbine lines; astern_form_area
# = C_xcb B T and wetted_surface S [m^2], nu_water [m^2/s] for the astern resistance.
ShipParams = namedtuple('ShipParams', (
    'L q mass A Bc Cc M_inv u_min astern_form_area wetted_surface nu_water rho D w t_ded '
    'propeller S_R l_R section band valve_lag '
    'valve_rate rudder_rate delta_max ahead astern k_friction ip steam_tau steam_rate windage'))


# ---- the equations (compiled) ------------------------------------------------------------------
@njit
def resistance(params, ur):
    """Surge force [N] of the hull's resistance at relative surge ur: ahead the report's
    q A2 u_r^2 (towing tests); astern (u_r < 0) the longitudinal current load of UFC 4-159-03,
    form drag C_xcb B T plus skin friction on S with the ITTC-57 line at Rn = |u_r| L / nu
    (|u_r| at least u_min there), times 1/2 rho u_r^2 (docs/ship.md#astern-resistance)."""
    P = ShipParams(*params)
    if ur >= 0.0:
        return P.q * P.A[1] * ur * ur
    rn = max(-ur, P.u_min) * P.L / P.nu_water
    c_f = 0.075 / (math.log10(rn) - 2.0) ** 2
    return 0.5 * P.rho * (P.astern_form_area + P.wetted_surface * c_f) * ur * ur


@njit
def hull_forces(params, ur, vr, r):
    """Hull X, Y, N (report eq. 6, docs/ship.md#hull-forces): the resistance, the other
    A terms in surge, the B and C terms in sway and yaw with the 1/u guard u_min."""
    P = ShipParams(*params)
    q, L = P.q, P.L
    A, Bc, Cc = P.A, P.Bc, P.Cc
    U = max(abs(ur), P.u_min)   # guard of the 1/u terms and the u-normalisation
    X = resistance(params, ur) + q * (A[2] * vr * vr + A[3] * L * L * r * r + A[4] * L * vr * r)
    terms = (U * vr, vr ** 3.0 / U, L * U * r, L ** 3.0 * r ** 3.0 / U, L * vr * vr * r / U,
             L * L * vr * r * r / U)
    Y, N = 0.0, 0.0
    for i in range(6):
        Y += Bc[i + 2] * terms[i]
        N += Cc[i + 2] * terms[i]
    return X, q * Y, q * L * N


@njit
def propeller(params, ur, n):
    """Thrust [N], load torque [N m], surge force [N] at relative surge ur, n [rev/s]
    (docs/ship.md#propeller): advance speed (1 - w) u_r, thrust deduction t."""
    P = ShipParams(*params)
    thrust, torque = thrust_torque(P.propeller, (1.0 - P.w) * ur, n, P.rho)
    t = P.t_ded if thrust > 0.0 else 0.0    # report: t = 0 under negative thrust
    return thrust, torque, (1.0 - t) * thrust


@njit
def rudder_forces(params, ur, vr, r, delta, thrust):
    """Report eqs. 11-15 (docs/ship.md#rudder): rudder wholly in the ultimate
    slipstream, geometric inflow."""
    P = ShipParams(*params)
    va = (1.0 - P.w) * ur
    jet = va * abs(va) + 8.0 * thrust / (math.pi * P.rho * P.D ** 2.0)
    if va >= 0.0:
        us = math.sqrt(jet) if jet > 0.0 else 0.0     # report: u_s = 0 under reversed thrust
    else:   # going astern (outside the report): signed momentum-theory speed
        us = math.copysign(math.sqrt(abs(jet)), jet)
    vl = vr - P.l_R * r
    usr2 = us * us + vl * vl
    if usr2 < 1e-12:
        return 0.0, 0.0, 0.0
    dv = math.atan2(vl, us)
    alpha = math.atan2(math.sin(delta - dv), math.cos(delta - dv))
    cl, cd = section_coefficients(P.section, alpha)
    k = 0.5 * P.rho * usr2 * P.S_R
    lift, drag = cl * k, cd * k
    sd, cdv = math.sin(dv), math.cos(dv)
    X = -lift * sd - drag * cdv
    Y = lift * cdv - drag * sd
    return X, Y, -P.l_R * Y


@njit
def shaft_torques(params, steam, n, load_torque):
    """Turbine, friction and propeller torque [N m]; n in rev/s."""
    P = ShipParams(*params)
    q_t = turbine_torque(steam, n, P.ahead, P.astern)
    return q_t, P.k_friction * n * abs(n), load_torque


@njit
def rates(t, x, params, delta_req, c_req, current, wind_n, wind_e, air_density):
    """d x / dt of the ship (docs/ship.md#equations-of-motion); delta_req the rudder
    order in the report's sign, c_req the engine order."""
    P = ShipParams(*params)
    psi = x[5]
    u, v, r = x[6], x[7], x[11]
    delta, valve, steam, omega = x[12], x[13], x[14], x[15]
    n = omega / TWO_PI
    c, s = math.cos(psi), math.sin(psi)
    cur = current_ned_at(t, current)
    uc, vc = c * cur[0] + s * cur[1], -s * cur[0] + c * cur[1]
    ur, vr = u - uc, v - vc

    Xh, Yh, Nh = hull_forces(params, ur, vr, r)
    thrust, q_prop, Xp = propeller(params, ur, n)
    Xr, Yr, Nr = rudder_forces(params, ur, vr, r, delta, thrust)
    Xw, Yw, Nw = windage_forces(P.windage, c * wind_n + s * wind_e - u,
                                -s * wind_n + c * wind_e - v, air_density)
    m = P.mass
    rhs = np.array((Xh + Xp + Xr + Xw + m * vr * r,
                    Yh + Yr + Yw - m * ur * r,
                    Nh + Nr + Nw))
    du_r, dv_r, dr = P.M_inv @ rhs

    d_delta, d_valve = steering_gear_rates(delta, valve, delta_req, P.band, P.valve_lag,
                                           P.valve_rate, P.rudder_rate, P.delta_max)
    d_steam = max(-P.steam_rate, min(P.steam_rate, (c_req - steam) / P.steam_tau))
    q_t, q_f, q_p = shaft_torques(params, steam, n, q_prop)
    d_omega = (q_t - q_p - q_f) / P.ip            # report eq. 24 with omega = 2 pi n

    xdot = np.zeros(16)
    xdot[0] = c * u - s * v
    xdot[1] = s * u + c * v
    xdot[5] = r
    xdot[6] = du_r + r * vc       # constant current: d/dt of its body components
    xdot[7] = dv_r - r * uc
    xdot[11] = dr
    xdot[12], xdot[13], xdot[14], xdot[15] = d_delta, d_valve, d_steam, d_omega
    return xdot


@njit
def step(t, x, dt, params, delta_req, c_req, current, wind_n, wind_e, air_density):
    """One classical RK4 step of `rates`, the command held."""
    a = (params, delta_req, c_req, current, wind_n, wind_e, air_density)
    k1 = rates(t, x, *a)
    k2 = rates(t + 0.5 * dt, x + 0.5 * dt * k1, *a)
    k3 = rates(t + 0.5 * dt, x + 0.5 * dt * k2, *a)
    k4 = rates(t + dt, x + dt * k3, *a)
    return x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


ShipModel.kernels = (rates, step)
