"""PC(H)-1 High Point foilborne at constant speed (Nagara 1974, NPS thesis; DSL listing). No ROS.

Source and every choice: docs/hydrofoil.md#equations-of-motion and the comments of
params/hydrofoil.yaml. The equations are compiled (models/jit.py). In short:
- Canard: forward foil C on one strut; aft foil = mid section M plus outboard panels P and S, the
  struts at P and S. Lift and drag per panel, F = q A C with q = rho u_r^2 / 2 (the listing's
  q = rho U^2 / 2 in calm water; u_r adds the wave's surge velocity), CL = CLa alpha + CLd delta
  + CL0, CD = CD0 + CDd delta, the flap deflection delta limited to +-flap_limit on lift and drag.
- alpha_i = fixed incidence + atan(w_r / u_r) with the local relative velocity v + w x r - v_wave
  (the listing's alpha = w_i/U + incidence to first order); body axes as the listing,
  FX = -FD + alpha FL, FZ = -FD alpha - FL (2-38..2-43 with the incidence in alpha).
- Struts: side force q (-2.15 beta) (chord SE), drag q cd chord SE (stand-in), applied at 40 % of
  the wetted length above the foil; submergence SE clamped at zero.
- A foil panel whose centre is above the local water surface (SE <= 0) gives no lift and no drag:
  reported by `events()` as broaching.
- Dynamics of the listing: u' = 0 (constant speed), v' = Y/m - r u, w' = Z/m + q u, p' = L/Ixx,
  q' = M/Iyy, r' = N/Izz; moments are the full sum of r_i x F_i (the listing's sums plus the
  yaw moment of differential drag, which the listing omits); gravity resolved exactly.
- Optional first-order flap servos (`flap_time_constant` > 0); the thesis has none (surface =
  command), which is the default.
"""
import math
from collections import namedtuple

import numpy as np
from numba.extending import register_jitable

from .base import CommandField, VesselModel
from .equations import first_order_rate_limited, rotation_ned_from_body
from .jit import njit, wave_points
from .products import dot3, kinematics

FLAPS = ('flap_forward', 'flap_aft_mid', 'flap_aft_port', 'flap_aft_starboard')
FOILS = ('forward', 'aft_mid', 'aft_port', 'aft_starboard')     # same order as FLAPS
WARN = 1   # diagnostic_msgs/DiagnosticStatus.WARN


class HydrofoilModel(VesselModel):
    name = 'hydrofoil'
    default_dt = 0.025      # the thesis's RK4 step (DELT)

    def __init__(self, params):
        super().__init__(params)
        p = self.param
        self.mass = p('mass', 0.0, low_open=True)
        self.inertia = np.array([p('inertia_xx', 0.0, low_open=True),
                                 p('inertia_yy', 0.0, low_open=True),
                                 p('inertia_zz', 0.0, low_open=True)])
        self.speed = p('speed', 0.0, low_open=True)
        self.thrust = p('thrust', 0.0)
        self.thrust_point = np.array([p('thrust_x'), 0.0, p('thrust_z')])
        self.flap_limit = p('flap_limit', 0.0, np.radians(30.0), low_open=True)
        self.flap_time_constant = p('flap_time_constant', 0.0, 10.0)
        self.flap_rate_limit = p('flap_rate_limit', 0.0, low_open=True) \
            if self.flap_time_constant > 0.0 else np.inf
        ax, az, ay = p('aft_x'), p('aft_z', 0.0, low_open=True), p('aft_outboard_y', 0.0)
        fx, fz = p('forward_x', 0.0, low_open=True), p('forward_z', 0.0, low_open=True)
        # foil panels C, M, P, S: position (body FRD), area, CLa, CLd, CL0, CD0, CDd, incidence
        self.foil_points = np.array([[fx, 0.0, fz], [ax, 0.0, az], [ax, -ay, az], [ax, ay, az]])
        self.foil_area = np.array([p('forward_area', 0.0, low_open=True),
                                   p('aft_mid_area', 0.0, low_open=True),
                                   p('aft_outboard_area', 0.0, low_open=True),
                                   p('aft_outboard_area', 0.0, low_open=True)])
        self.cl_alpha = np.array([p('forward_cl_alpha'), p('aft_mid_cl_alpha'),
                                  p('aft_outboard_cl_alpha'), p('aft_outboard_cl_alpha')])
        self.cl_delta = np.array([p('forward_cl_delta'), p('aft_mid_cl_delta'),
                                  p('aft_outboard_cl_delta'), p('aft_outboard_cl_delta')])
        self.cl0 = np.array([p('forward_cl0'), 0.0, 0.0, 0.0])
        self.cd0 = np.array([p('forward_cd0', 0.0), p('aft_cd0', 0.0), p('aft_cd0', 0.0),
                             p('aft_cd0', 0.0)])
        self.cd_delta = np.array([p('forward_cd_delta'), p('aft_cd_delta'), p('aft_cd_delta'),
                                  p('aft_cd_delta')])
        self.incidence = np.array([p('forward_incidence', -0.2, 0.2)]
                                  + [p('aft_incidence', -0.2, 0.2)] * 3)
        # struts C, P, S: lower end at the foil depth
        sy = p('aft_strut_y', 0.0)
        self.strut_points = np.array([[fx, 0.0, fz], [ax, -sy, az], [ax, sy, az]])
        self.strut_chord = p('strut_chord', 0.0, low_open=True)
        self.strut_side_slope = p('strut_side_slope')
        self.strut_cd = p('strut_drag_coefficient', 0.0)
        self.strut_force_point = p('strut_force_point', 0.0, 1.0)
        # every point whose local water is needed: 4 foils and 2 aft struts (the forward strut
        # shares the forward foil's point)
        self._points = np.vstack([self.foil_points, self.strut_points[1:]])
        self.command_fields = {f: CommandField(1, -self.flap_limit, self.flap_limit)
                               for f in FLAPS}
        self.extra_state_names = FLAPS if self.flap_time_constant > 0.0 else ()
        self.kernel_params = tuple(HydrofoilParams(
            mass=self.mass, inertia=self.inertia, thrust=self.thrust,
            thrust_z=float(self.thrust_point[2]), flap_limit=self.flap_limit,
            flap_time_constant=self.flap_time_constant, flap_rate_limit=self.flap_rate_limit,
            servos=bool(self.extra_state_names), foil_points=self.foil_points,
            foil_area=self.foil_area, cl_alpha=self.cl_alpha, cl_delta=self.cl_delta,
            cl0=self.cl0, cd0=self.cd0, cd_delta=self.cd_delta, incidence=self.incidence,
            strut_points=self.strut_points, strut_chord=self.strut_chord,
            strut_side_slope=self.strut_side_slope, strut_cd=self.strut_cd,
            strut_force_point=self.strut_force_point))

    # ---- state ------------------------------------------------------------------------------
    def initial_state(self, initial=None):
        """Defaults to the constant speed U; flap states (with servos) start at zero."""
        initial = dict(initial or {})
        initial.setdefault('u', self.speed)
        return super().initial_state(initial)

    def flap_angles(self, x, cmd):
        """Flap deflections [rad] in FOILS order, limited to +-flap_limit."""
        if self.extra_state_names:
            flaps = x[12:16]
        else:
            flaps = np.array([float(cmd[f][0]) for f in FLAPS])
        return np.clip(flaps, -self.flap_limit, self.flap_limit)

    # ---- water at the craft -----------------------------------------------------------------
    def water(self, t, x, env):
        """NED positions of the points, the local wave elevation (up) and the wave particle
        velocity in body axes."""
        return water(float(t), np.asarray(x, dtype=float), self._points, *_sea(env))

    def submergence(self, t, x, env):
        """Depth of the foil panel centres below the local water surface [m] (FOILS order)."""
        ned, eta, _ = self.water(t, x, env)
        return ned[0:4, 2] + eta[0:4]

    # ---- dynamics ---------------------------------------------------------------------------
    def forces(self, t, x, cmd, env):
        """Body force and moment about the CG (FRD, SI), foil submergences and lifts."""
        force, moment, depth, lift = forces(float(t), np.asarray(x, dtype=float),
                                            *self.kernel_args(cmd, env))
        return np.array(force), np.array(moment), depth, lift

    def kernel_args(self, cmd, env):
        demand = tuple(float(cmd[f][0]) for f in FLAPS)
        return (self.kernel_params, self._points, demand, env.water_density, env.gravity) \
            + _sea(env)

    # ---- outputs ----------------------------------------------------------------------------
    def truth_extra(self, t, x, xdot, env):
        """Foil submergences, wave elevation at the CG, body angular acceleration (for
        accelerometers away from the CG)."""
        wave_cg = 0.0 if env.waves is None else float(env.waves.elevation(t, x[0], x[1]))
        return {'foil_submergence': self.submergence(t, x, env), 'wave_elevation_cg': wave_cg,
                'angular_acceleration': xdot[9:12]}

    def actuator_state(self, t, x, cmd, env):
        f = self.flap_angles(x, cmd)
        return {'flaps': {'forward': f[0], 'aft_mid': f[1], 'aft_port': f[2],
                          'aft_starboard': f[3]}}

    def events(self, t, x, env):
        """Broaching: a foil panel centre above the local water surface (it then has no lift)."""
        foils = self.submergence(t, x, env)
        out = [FOILS[i] for i in range(4) if foils[i] <= 0.0]
        if not out:
            return []
        detail = ', '.join(f'{n} {foils[FOILS.index(n)]:.2f} m' for n in out)
        return [(WARN, 'broaching', f'foil out of the water, no lift: {detail}')]



_CALM = (np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0), 1.0, 0.0)


def _sea(env):
    """The waves as the compiled equations take them (WaveField.terms; no components: calm)."""
    return _CALM if env.waves is None else env.waves.terms


# The parameters as the compiled equations take them (SI, body FRD): per foil panel (FOILS
# order) its point, area, CL_alpha, CL_delta, CL0, CD0, CD_delta, incidence; the struts C, P, S
# (the forward one at the forward foil's point); servos: the flaps are states (x[12:16]).
HydrofoilParams = namedtuple('HydrofoilParams', (
    'mass inertia thrust thrust_z flap_limit flap_time_constant flap_rate_limit servos '
    'foil_points foil_area cl_alpha cl_delta cl0 cd0 cd_delta incidence strut_points '
    'strut_chord strut_side_slope strut_cd strut_force_point'))


# ---- the equations (compiled) ------------------------------------------------------------------
@njit
def water(t, x, points, *sea):
    """NED positions of the points (rows), the local wave elevation (up) and the wave particle
    velocity in body axes (rows: R' v_ned)."""
    R = rotation_ned_from_body(x[3], x[4], x[5])
    n = points.shape[0]
    ned = np.empty((n, 3))
    for i in range(n):
        for j in range(3):
            ned[i, j] = x[j] + dot3(points[i, 0], points[i, 1], points[i, 2],
                                    R[j, 0], R[j, 1], R[j, 2])
    eta, vel = wave_points(t, ned[:, 0].copy(), ned[:, 1].copy(), ned[:, 2].copy(), True, *sea)
    body = np.empty((n, 3))
    for i in range(n):
        for j in range(3):
            body[i, j] = dot3(vel[i, 0], vel[i, 1], vel[i, 2], R[0, j], R[1, j], R[2, j])
    return ned, eta, body


@njit
def forces(t, x, params, points, demand, rho, g, *sea):
    """Body force and moment about the CG (FRD, SI), foil submergences and lifts
    (docs/hydrofoil.md#foil-panels, #struts, #forces-and-moments); the flaps are the commanded
    angles or, with servos, the state's."""
    P = HydrofoilParams(*params)
    u, v, w, p, q, r = x[6], x[7], x[8], x[9], x[10], x[11]
    R = rotation_ned_from_body(x[3], x[4], x[5])
    ned, eta, wave = water(t, x, points, *sea)
    depth = np.empty(4)
    lift = np.empty(4)
    # sums of the forces and of the moments' terms, each accumulated from 0.0 in index order
    ffx_sum = fsx_sum = fsy_sum = ffz_sum = 0.0
    m_fy_ffz = m_sz_fsy = m_foil = m_sz_fsx = m_fy_ffx = m_strut = 0.0

    # foils: only x and z forces; local heave velocity w + p y_i - q x_i; F = q A C with
    # q = rho u_r^2 / 2, none when the panel centre is out of the water
    for i in range(4):
        depth[i] = ned[i, 2] + eta[i]
        flap = x[12 + i] if P.servos else demand[i]
        flap = _minimum(_maximum(flap, -P.flap_limit), P.flap_limit)
        fx_, fy_, fz_ = P.foil_points[i, 0], P.foil_points[i, 1], P.foil_points[i, 2]
        w_r = w + p * fy_ - q * fx_ - wave[i, 2]
        u_r = u - wave[i, 0]             # the listing's u_i = U: no q and r arm terms
        alpha = P.incidence[i] + math.atan2(w_r, u_r)
        q_dyn = 0.5 * rho * u_r ** 2 * P.foil_area[i] * (1.0 if depth[i] > 0.0 else 0.0)
        lift[i] = q_dyn * (P.cl_alpha[i] * alpha + P.cl_delta[i] * flap + P.cl0[i])
        drag = q_dyn * (P.cd0[i] + P.cd_delta[i] * flap)
        ffx = -drag + alpha * lift[i]
        ffz = -drag * alpha - lift[i]
        ffx_sum += ffx
        ffz_sum += ffz
        m_fy_ffz += fy_ * ffz
        m_foil += fz_ * ffx - fx_ * ffz
        m_fy_ffx += fy_ * ffx

    # struts (the forward one at the forward foil's point, water points 0, 4, 5): x and y
    # forces; local sway velocity v + r x_i - p z_i at the foil depth, as the listing
    for k in range(3):
        i = 0 if k == 0 else k + 3
        sx, sy, sz = P.strut_points[k, 0], P.strut_points[k, 1], P.strut_points[k, 2]
        se = _maximum(ned[i, 2] + eta[i], 0.0)
        u_s = u - wave[i, 0]
        beta = math.atan2(v + r * sx - p * sz - wave[i, 1], u_s)
        q_s = 0.5 * rho * u_s ** 2 * P.strut_chord * se
        side = q_s * P.strut_side_slope * beta
        s_drag = q_s * P.strut_cd
        fsx = -s_drag - beta * side
        fsy = -beta * s_drag + side
        sz_at = sz - P.strut_force_point * se     # force point 40 % of SE above the foil
        fsx_sum += fsx
        fsy_sum += fsy
        m_sz_fsy += sz_at * fsy
        m_sz_fsx += sz_at * fsx
        m_strut += sx * fsy - sy * fsx

    mg = P.mass * g                           # gravity R' (0, 0, m g)
    force = np.array((ffx_sum + fsx_sum + P.thrust + mg * R[2, 0], fsy_sum + mg * R[2, 1],
                      ffz_sum + mg * R[2, 2]))
    # sum of r_i x F_i: foils (Fx, 0, Fz), struts (Fx, Fy, 0), thrust (T, 0, 0) at y = 0
    moment = np.array((m_fy_ffz - m_sz_fsy, m_foil + m_sz_fsx + P.thrust_z * P.thrust,
                       -m_fy_ffx + m_strut))
    return force, moment, depth, lift


@register_jitable
def _maximum(a, b):
    """np.maximum of two floats (a tie keeps a; NaN wins)."""
    return a if a >= b or a != a else b


@register_jitable
def _minimum(a, b):
    """np.minimum of two floats (a tie keeps a; NaN wins)."""
    return a if a <= b or a != a else b


@njit
def rates(t, x, params, points, demand, rho, g, *sea):
    """d x / dt of the hydrofoil (docs/hydrofoil.md#rigid-body-at-constant-speed): the listing's
    rigid-body equations (constant speed u' = 0, no gyroscopic or Ixz terms)."""
    P = HydrofoilParams(*params)
    force, moment, _, _ = forces(t, x, params, points, demand, rho, g, *sea)
    u, q, r = x[6], x[10], x[11]
    xdot = np.zeros(x.shape[0])
    xdot[0:6] = kinematics(x[0:6], x[6:12])
    xdot[7] = force[1] / P.mass - r * u
    xdot[8] = force[2] / P.mass + q * u
    xdot[9:12] = moment / P.inertia
    if P.servos:
        for i in range(4):
            order = min(max(demand[i], -P.flap_limit), P.flap_limit)
            xdot[12 + i] = first_order_rate_limited(x[12 + i], order, P.flap_time_constant,
                                                    P.flap_rate_limit)
    return xdot


@njit
def step(t, x, dt, params, points, demand, rho, g, *sea):
    """One classical RK4 step of `rates`, the command held."""
    a = (params, points, demand, rho, g) + sea
    k1 = rates(t, x, *a)
    k2 = rates(t + 0.5 * dt, x + 0.5 * dt * k1, *a)
    k3 = rates(t + 0.5 * dt, x + 0.5 * dt * k2, *a)
    k4 = rates(t + dt, x + dt * k3, *a)
    return x + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


HydrofoilModel.kernels = (rates, step)
