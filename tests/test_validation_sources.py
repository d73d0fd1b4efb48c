"""The sources' own equations (vessel_sim/validation/sources.py) against figures computed
another way, and the statement files' sibling rows against them: a sibling's expected value is
the figure of the source's own equations, to the digits the row prints."""
import numpy as np
import pytest

from vessel_sim.validation import figures, sources
from vessel_sim.validation.statements import load_rows, parse_value


@pytest.fixture(scope='module')
def rows():
    return {r['id']: r for r in load_rows()}


def expected(row):
    return parse_value(row['expected'])[0]


def test_the_roll_loop_is_the_characteristic_polynomial_of_its_equation():
    # s^2 (1 + 0.0667 s) + 0.1 * 82 (1 + 0.667 s) = 0: the thesis's roll equation and lead network
    direct = np.roots([0.0667, 1.0, 8.2 * 0.667, 8.2])
    assert np.allclose(np.sort_complex(sources.hydrofoil_thesis_roots('roll')),
                       np.sort_complex(direct))


def test_the_pitch_heave_loop_has_the_roots_the_thesis_tfs_give():
    # the closed loop of the thesis's (rounded) transfer-function matrix, K1 = 5, K2 = -98, as
    # recomputed by hand from the thesis: -1.97, -2.31, -6.55, -7.56
    roots = np.sort(np.real(sources.hydrofoil_thesis_roots('mimo')))
    assert np.allclose(roots, [-7.56, -6.55, -2.31, -1.97], atol=0.03)


def test_without_the_flap_limit_the_height_step_is_045_s_with_11_percent(monkeypatch):
    monkeypatch.setattr(sources, 'FLAP_LIMIT', 1e9)
    r = sources.hydrofoil_thesis_response('s1')
    assert abs(r['rise_time'] - 0.45) < 0.005 and abs(r['overshoot_pct'] - 11.0) < 0.5


def test_a_step_down_mirrors_the_step_up_and_the_roll_recoveries_each_other():
    assert sources.hydrofoil_thesis_response('s1') == sources.hydrofoil_thesis_response('s2')
    assert sources.hydrofoil_thesis_response('s5') == sources.hydrofoil_thesis_response('s6')


@pytest.mark.parametrize('run', ['s1', 's2', 's3', 's4', 's5', 's6', 's7'])
def test_the_hydrofoil_run_siblings_expect_the_thesis_equations_figures(rows, run):
    figure = sources.hydrofoil_thesis_response(run)
    assert abs(expected(rows[f'hydrofoil.{run}.rise_time_tf']) - figure['rise_time']) <= 0.0051
    over = rows.get(f'hydrofoil.{run}.overshoot_tf')
    if over:
        assert abs(expected(over) - figure['overshoot_pct']) <= 0.051
    else:                                   # the roll recoveries do not overshoot
        assert figure['overshoot_pct'] < 0.05


def test_the_design_siblings_expect_the_thesis_equations_roots(rows):
    mimo = figures.natural_frequency(sources.hydrofoil_thesis_roots('mimo'))
    assert abs(expected(rows['hydrofoil.design.mimo.natural_frequency_tf']) - mimo) <= 0.0051
    roll = figures.slowest_root(sources.hydrofoil_thesis_roots('roll'))
    assert abs(expected(rows['hydrofoil.design.roll.slowest_root_tf']) - roll) <= 0.0051


def test_the_rov_table_rises_like_v_to_the_2_55_where_its_motor_equation_gives_1(rows):
    table = list(rows.values())
    for axis in ('surge', 'sway', 'heave', 'yaw'):
        thrusts = sources.rov_thrust_table(table, axis)
        assert sorted(thrusts) == [0.7, 0.8, 0.9, 1.0, 1.5, 3.0]
        assert abs(figures.thrust_exponent(thrusts) - 2.55) < 0.01
        assert expected(rows[f'rov.thrust_table.{axis}.motor_equation']) == 1.0
        assert figures.thrust_exponent({v: 7.0 * v for v in thrusts}) == pytest.approx(1.0)
