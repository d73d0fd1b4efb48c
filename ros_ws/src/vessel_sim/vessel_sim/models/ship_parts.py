"""Rudder section curves, steering gear, steam turbine and windage of the container ship.

Source: the TNO "Abel Tasman" report (docs/ship.md#rudder, docs/ship.md#steering-gear,
docs/ship.md#steam-turbine-and-shaft, docs/ship.md#wind). The rudder curves and wind
coefficients of the report are lost; the stand-ins here are named and sourced in
params/ship.yaml. Angles in rad, the report's rudder sign (positive to port). The parameter sets
are named tuples (the compiled equations take them as plain tuples); the functions are compiled
(models/jit.py). No ROS imports.
"""
import math
from collections import namedtuple

from .jit import njit

# C_L, C_D over the whole circle of angle of attack (odd / even in alpha).
# Below stall a straight line through (alpha_stall, C_L,max): C_L,max = 0.67 at 23 deg is the
# one point the report keeps. Beyond stall a flat-plate normal force C_N = c_n_max sin(alpha)
# (C_L = C_N cos, C_D = C_D0 + C_N sin), reached linearly over `blend` so that the stall is
# abrupt but continuous. Induced drag below stall C_L^2 / (pi e Lambda):
# k_induced = 1 / (pi e Lambda).
RudderSection = namedtuple('RudderSection', 'cl_max alpha_stall blend slope cn_max cd0 k_induced')


def make_rudder_section(cl_max, alpha_stall, stall_blend, cn_max, cd0, aspect_ratio, oswald):
    return RudderSection(cl_max, alpha_stall, stall_blend, cl_max / alpha_stall, cn_max, cd0,
                         1.0 / (math.pi * oswald * aspect_ratio))


@njit
def _plate(s, a):
    cn = s.cn_max * math.sin(a)
    return cn * math.cos(a), s.cd0 + cn * math.sin(a)


@njit
def section_coefficients(section, alpha):
    """(C_L, C_D) of the rudder section (a RudderSection as a tuple) at angle of attack alpha
    (docs/ship.md#rudder)."""
    s = RudderSection(*section)
    a = abs(alpha)
    if a <= s.alpha_stall:
        cl = s.slope * a
        cd = s.cd0 + s.k_induced * cl * cl
    elif a >= s.alpha_stall + s.blend:
        cl, cd = _plate(s, a)
    else:
        f = (a - s.alpha_stall) / s.blend
        cl0 = s.cl_max
        cd0 = s.cd0 + s.k_induced * cl0 * cl0
        cl1, cd1 = _plate(s, s.alpha_stall + s.blend)
        cl, cd = cl0 + f * (cl1 - cl0), cd0 + f * (cd1 - cd0)
    return math.copysign(cl, alpha), cd


@njit
def steering_gear_rates(delta, valve, delta_req, band, valve_lag, valve_rate_limit,
                        rudder_rate, delta_max):
    """(d delta/dt, d valve/dt) of the servo-valve steering gear (report eq. 26,
    docs/ship.md#steering-gear): k_req = (delta_req - delta)/band within +-1, valve
    lag with a rate limit, rudder rate proportional to the valve opening, stopped at the
    hard-over angle."""
    k_req = max(-1.0, min(1.0, (delta_req - delta) / band))
    dk = max(-valve_rate_limit, min(valve_rate_limit, (k_req - valve) / valve_lag))
    d_delta = rudder_rate * valve
    if (delta >= delta_max and d_delta > 0.0) or (delta <= -delta_max and d_delta < 0.0):
        d_delta = 0.0
    return d_delta, dk


@njit
def turbine_torque(steam, n, ahead, astern):
    """Goodwin torque-speed line (report eq. 21, docs/ship.md#steam-turbine-and-shaft):
    Q = Q_max c ((a+1) - a n/n_max) with the ahead or astern characteristic chosen by the sign
    of the steam fraction c; n in rev/s. `ahead`/`astern` are (Q_max [N m], n_max [rev/s], a)."""
    if steam >= 0.0:
        q_max, n_max, a = ahead
        return q_max * steam * ((a + 1.0) - a * n / n_max)
    q_max, n_max, a = astern
    return q_max * steam * ((a + 1.0) + a * n / n_max)   # astern speed is -n


# Blendermann (1994) coefficients, "container ship, loaded" (MSS `blendermann94.m`), as a
# stand-in for the report's lost figs. 10-12. Forces on the frontal area A_F (X) and the
# lateral area A_L = the report's S_w (Y, N with arm L); s_l the windage centroid's x,
# cd_l = cd_l_af A_F / A_L.
Windage = namedtuple('Windage', 'cd_t cd_l_af delta af al length s_l cd_l')


def make_windage(cd_t, cd_l_af, delta, frontal_area, lateral_area, length, centroid_x):
    return Windage(cd_t, cd_l_af, delta, frontal_area, lateral_area, length, centroid_x,
                   cd_l_af * frontal_area / lateral_area)


@njit
def windage_forces(windage, u_wr, v_wr, air_density):
    """X, Y, N [N, N, N m] from the apparent wind velocity in body axes (where the air goes,
    report eqs. 16-20, docs/ship.md#wind); gamma = angle the apparent wind comes from,
    relative to the bow, clockwise (0 = head wind)."""
    w = Windage(*windage)
    speed2 = u_wr * u_wr + v_wr * v_wr
    if speed2 < 1e-12:
        return 0.0, 0.0, 0.0
    beta_wr = math.atan2(v_wr, u_wr)                  # report: 180 deg = head wind
    gamma = math.atan2(-math.sin(beta_wr), -math.cos(beta_wr))   # = beta_wr + pi, wrapped
    s2 = math.sin(2.0 * gamma)
    den = 1.0 - 0.5 * w.delta * (1.0 - w.cd_l / w.cd_t) * s2 * s2
    cx = -w.cd_l_af * math.cos(gamma) / den
    cy = -w.cd_t * math.sin(gamma) / den          # wind from starboard pushes to port
    cn = (w.s_l / w.length - 0.18 * (abs(gamma) - 0.5 * math.pi)) * cy
    qa = 0.5 * air_density * speed2
    return qa * cx * w.af, qa * cy * w.al, qa * cn * w.al * w.length
