"""The ROV's tether drag (vessel_sim/models/rov.py `tether_force`, docs/rov.md#tether) against
hand calculations: a straight cable of length L from its surface end to the vehicle, normal drag
1/2 rho C_D d |w_n| w_n on each element (velocity s nu - nu_c at a fraction s from the surface
end), the share s of it on the vehicle."""
import math
import os

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from vessel_sim.config import load_vessel_config
from vessel_sim.environment.world import Environment
from vessel_sim.models.base import ParameterError, rk4_step, rotation_ned_from_body
from vessel_sim.models.rov import RovModel, tether_force, thrusts

PARAMS = os.path.join(os.path.dirname(__file__), '..', 'ros_ws', 'src', 'vessel_sim', 'params',
                      'rov.yaml')
RHO = 1025.0
# the report's 130 m, VideoRay Neutral 11.18 mm, C_D 1.2 (params/rov.yaml)
L, D, CD = 130.0, 0.01118, 1.2
# 1/2 rho C_D d L: the drag of the whole tether at 1 m/s across it [N s^2/m^2]
WHOLE = 0.5 * RHO * CD * D * L          # = 893.84


def model(**changes):
    params = load_vessel_config('rov', path=PARAMS)['model']
    params.update({'tether_surface_north': -129.9, 'tether_surface_east': 0.0}, **changes)
    return RovModel(params)


def force(m, nu, nu_c, position=(0.0, 0.0, 5.0), euler=(0.0, 0.0, 0.0)):
    R = rotation_ned_from_body(*euler)
    return tether_force(m.kernel_params, R, np.array(position, float), np.array(nu, float),
                        np.array(nu_c, float), RHO)


def test_the_parameter_file_holds_the_report_tether():
    m = model()
    assert (m.tether_length, m.tether_diameter, m.tether_drag_coefficient) == (L, D, CD)


def test_moving_across_it_in_still_water_drags_a_quarter():
    # w_n = s v: F = -WHOLE v|v| integral s^3 ds = -WHOLE v^2 / 4 = 143.0 N at 0.8 m/s
    assert WHOLE / 4 * 0.8 ** 2 == pytest.approx(143.01, abs=0.01)
    f = force(model(), nu=(0.0, 0.8, 0.0), nu_c=(0.0, 0.0, 0.0))
    assert f == pytest.approx([0.0, -WHOLE / 4 * 0.8 ** 2, 0.0], abs=1e-9)


def test_current_across_it_pushes_the_vehicle_at_rest_with_half():
    # w_n = -c: F = +WHOLE c|c| integral s ds = WHOLE c^2 / 2 = 40.22 N at 0.3 m/s, downstream
    assert WHOLE / 2 * 0.3 ** 2 == pytest.approx(40.22, abs=0.01)
    f = force(model(), nu=(0.0, 0.0, 0.0), nu_c=(0.0, 0.3, 0.0))
    assert f == pytest.approx([0.0, WHOLE / 2 * 0.3 ** 2, 0.0], abs=1e-9)


def test_only_the_flow_across_the_line_counts():
    m = model()
    along = np.array([-129.9, 0.0, -5.0]) / math.hypot(129.9, 5.0)   # towards the surface end
    assert force(m, nu=0.7 * along, nu_c=(0, 0, 0)) == pytest.approx([0, 0, 0], abs=1e-9)
    assert force(m, nu=(0, 0, 0), nu_c=-0.3 * along) == pytest.approx([0, 0, 0], abs=1e-9)
    # a current at 30 deg to the line (east is normal to it): the part c sin(30 deg) across it
    c = 0.3 * (-math.cos(math.radians(30.0)) * along
               + math.sin(math.radians(30.0)) * np.array([0.0, 1.0, 0.0]))
    f = force(m, nu=(0, 0, 0), nu_c=c)
    c_n = c - (c @ along) * along
    assert f == pytest.approx(WHOLE / 2 * np.linalg.norm(c_n) * c_n, abs=1e-9)
    assert np.linalg.norm(f) == pytest.approx(WHOLE / 2 * (0.3 * 0.5) ** 2, rel=1e-9)


def test_body_axes_follow_the_heading():
    # heading east: the current from the west (flowing east) is ahead-on in body axes
    m = model()
    f = force(m, nu=(0, 0, 0), nu_c=(0.3, 0.0, 0.0), euler=(0.0, 0.0, math.pi / 2))
    assert f == pytest.approx([WHOLE / 2 * 0.09, 0.0, 0.0], abs=1e-9)


def test_moving_through_a_current_matches_the_integral():
    # vehicle and current both across the line, in opposite directions and at an angle: the
    # eight-point rule against adaptive quadrature of the same integrand
    m = model()
    along = np.array([-129.9, 0.0, -5.0]) / math.hypot(129.9, 5.0)
    for nu, nu_c in (((0.0, 0.5, 0.1), (0.0, 0.3, 0.0)), ((0.2, -0.6, 0.0), (0.0, 0.3, 0.0)),
                     ((0.0, 0.2, 0.0), (0.05, 0.25, 0.0))):
        nu, nu_c = np.array(nu), np.array(nu_c)

        def element(s, i, nu, nu_c):
            w = s * nu - nu_c
            w_n = w - (w @ along) * along
            return -WHOLE * s * np.linalg.norm(w_n) * w_n[i]
        expected = [quad(element, 0.0, 1.0, args=(i, nu, nu_c), points=[0.6], limit=200)[0]
                    for i in range(3)]
        f = force(m, nu, nu_c)
        assert np.linalg.norm(f - expected) < 1e-3 * np.linalg.norm(expected)


def test_the_force_enters_the_surge_sway_heave_equations_at_the_cg():
    tethered, free = model(), model(tether_length=0.0)
    env = Environment({'current': {'speed': 0.3, 'direction': math.pi / 2}, 'seabed_depth': 15})
    x = tethered.initial_state({'down': 5.0, 'u': 0.4, 'v': 0.2, 'w': -0.1})
    cmd = tethered.default_command()
    diff = tethered.derivatives(0.0, x, cmd, env) - free.derivatives(0.0, x, cmd, env)
    f = force(tethered, nu=x[6:9], nu_c=(0.0, 0.3, 0.0))
    assert diff[6:9] == pytest.approx(f / tethered.inertia[0:3], rel=1e-12)
    assert diff[9:12] == pytest.approx([0.0, 0.0, 0.0], abs=1e-15)   # no moment
    assert np.all(diff[0:6] == 0.0) and np.all(diff[12:] == 0.0)


def test_full_ahead_across_the_tether_settles_where_thrust_meets_both_drags():
    # The speed trial's balance without its geometry change: the surface end 100 km abeam, so
    # the line stays across the run; no net buoyancy and the drag centre at the CG, so the
    # vehicle stays level. The integrated surge speed against the root of
    # 2 T(u) = b u + c u^2 + WHOLE u^2 / 4 from the model's own thrust function.
    m = model(tether_surface_north=0.0, tether_surface_east=-1e5, net_buoyancy=0.0,
              drag_centre_height=0.0)
    b, c = m.drag[0][0], m.drag[0][1]
    omega = math.sqrt(100.0 / (RHO * m.kt_per_rho[0]))    # the speed loop's shaft speed for 100 N
    shafts = np.array([omega, omega, 0.0, 0.0])

    def surplus(u):
        return sum(thrusts(m.kernel_params, shafts, u, 0.0, 0.0, 0.0, RHO)[0:2]) \
            - b * u - c * u * u - WHOLE / 4 * u * u
    expected = brentq(surplus, 0.1, 2.0)
    assert expected == pytest.approx(0.77, abs=0.01)
    env = Environment({'seabed_depth': 40})
    x, cmd = m.initial_state({'down': 20.0}), {'thrusters': np.array([100.0, 100.0, 0, 0])}
    for k in range(4000):
        x = rk4_step(m, k * 0.01, x, cmd, env, 0.01)
    assert x[6] == pytest.approx(expected, rel=1e-4)
    assert abs(x[7]) < 0.01 and abs(x[11]) < 1e-9     # the line turns by 3e-4 rad in the run


def test_length_zero_switches_it_off():
    f = force(model(tether_length=0.0), nu=(0.5, 0.5, 0.0), nu_c=(0.0, 0.3, 0.0))
    assert np.all(f == 0.0)


@pytest.mark.parametrize('key,value', [('tether_length', -130.0), ('tether_diameter', 0.0),
                                       ('tether_drag_coefficient', -1.2)])
def test_invalid_tether_parameter_names_itself(key, value):
    with pytest.raises(ParameterError) as err:
        model(**{key: value})
    assert err.value.name == key


def test_speed_trial_measures_on_a_known_run():
    from vessel_sim.metrics.rov import speed_trial
    # surge u = 0.9 (1 - exp(-t/2)) north, 0.1 m/s to starboard, rising 0.01 m/s, for 60 s
    t = np.arange(0.0, 60.0 + 1e-9, 0.02)
    u = 0.9 * (1.0 - np.exp(-t / 2.0))
    north = 0.9 * (t - 2.0 * (1.0 - np.exp(-t / 2.0)))
    series = {'/rov/state': {'t': t, 'surge': u, 'speed_over_ground': np.hypot(u, 0.1),
                             'north': north, 'east': 0.1 * t, 'down': 20.0 - 0.01 * t}}
    m = speed_trial(series, {'vessel': 'rov'})
    assert m['top_speed_m_s'] == pytest.approx(0.9, abs=1e-4)
    assert m['top_speed_over_ground_m_s'] == pytest.approx(math.hypot(0.9, 0.1), abs=1e-4)
    assert m['final_speed_m_s'] == pytest.approx(0.9, abs=1e-4)
    assert abs(m['final_acceleration_m_s2']) < 1e-4
    assert m['time_to_90_percent_s'] == pytest.approx(2.0 * math.log(10.0), abs=0.02)
    assert m['distance_m'] == pytest.approx(math.hypot(north[-1], 6.0), abs=1e-3)
    assert m['depth_change_m'] == pytest.approx(-0.6, abs=1e-4)
    assert m['top_speed_over_report'] == pytest.approx(0.9 / 0.8, abs=1e-4)
