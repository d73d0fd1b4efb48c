"""Thruster sets as data (vessel_sim/models/thrusters.py): the configuration matrix from each
thruster's position and direction against closed forms, the rows a set pushes, and the errors of
a badly written entry."""
import math
import os

import numpy as np
import pytest

from vessel_sim.config import load_vessel_config
from vessel_sim.models.base import ParameterError
from vessel_sim.models.thrusters import ThrusterSet, axis_names
from vessel_sim.simulation import Simulation

PARAMS = os.path.join(os.path.dirname(__file__), '..', 'ros_ws', 'src', 'vessel_sim', 'params',
                      'rov.yaml')


def thruster(name, position, direction, low=-50.0, high=80.0, **extra):
    return {'name': name, 'position': list(position), 'direction': list(direction),
            'thrust_min': low, 'thrust_max': high, **extra}


def catamaran(depth=0.0, half_beam=0.5, x=-2.0):
    """Two propellers side by side, ahead, `depth` below the CG (FRD z)."""
    return ThrusterSet([thruster('port', (x, -half_beam, depth), (1.0, 0.0, 0.0)),
                        thruster('starboard', (x, half_beam, depth), (1.0, 0.0, 0.0))])


def test_a_thrusters_column_is_its_force_and_its_moment_about_the_origin():
    # force F along +z (down) at (1, 2, 3): moment r x F = (y F, -x F, 0)
    ts = ThrusterSet([thruster('t', (1.0, 2.0, 3.0), (0.0, 0.0, 1.0))])
    assert ts.wrench_matrix[:, 0] == pytest.approx([0.0, 0.0, 1.0, 2.0, -1.0, 0.0], abs=1e-15)
    assert ts.rows == (2, 3, 4)


def test_two_opposed_thrusters_make_a_pure_yaw_couple():
    # ahead at port, astern at starboard, both 0.4 m out: equal thrusts turn the bow to
    # starboard with N = 2 a f and no net force
    a, f = 0.4, 30.0
    ts = ThrusterSet([thruster('port', (0.0, -a, 0.0), (1.0, 0.0, 0.0)),
                      thruster('starboard', (0.0, a, 0.0), (-1.0, 0.0, 0.0))])
    assert ts.rows == (0, 5)
    assert ts.wrench_matrix @ [f, f] == pytest.approx([0, 0, 0, 0, 0, 2 * a * f], abs=1e-12)


def test_a_catamarans_two_propellers_push_surge_and_yaw():
    ts = catamaran()
    assert ts.names == ('port', 'starboard') and len(ts) == 2
    assert ts.rows == (0, 5)
    # X = f1 + f2, N = b (f1 - f2) with b the half beam (docs/frames-and-units.md: N bow to
    # starboard)
    assert ts.configuration == pytest.approx(np.array([[1.0, 1.0], [0.5, -0.5]]), abs=1e-15)
    assert np.linalg.matrix_rank(ts.configuration) == 2
    assert axis_names(ts.rows) == 'surge and yaw'
    np.testing.assert_array_equal(ts.thrust_min, [-50.0, -50.0])
    np.testing.assert_array_equal(ts.thrust_max, [80.0, 80.0])


def test_propellers_below_the_cg_also_pitch_the_bow_up_at_one_rank_short():
    # 0.3 m below the CG a forward thrust pitches the bow up by M = 0.3 f each: X and M are
    # always in proportion, so three rows are pushed but only two independently
    ts = catamaran(depth=0.3)
    assert ts.rows == (0, 4, 5)
    assert ts.configuration[1] == pytest.approx([0.3, 0.3], abs=1e-15)
    assert np.linalg.matrix_rank(ts.configuration) == 2


def test_the_rovs_set_is_its_documented_layout():
    # docs/rov.md#layout-and-configuration-matrix: F1/F2 ahead on arms 0.30 m to port and
    # starboard; F3/F4 inclined 45 deg below the horizontal, to port/starboard and down, on their
    # axes through the roll axis, 0.30 m from it
    ts = ThrusterSet(load_vessel_config('rov', path=PARAMS)['model']['thrusters'])
    c = math.cos(math.radians(45.0))
    assert ts.names == ('F1_port_horizontal', 'F2_starboard_horizontal', 'F3_port_inclined',
                        'F4_starboard_inclined')
    assert ts.axes == pytest.approx(np.array([[1, 0, 0], [1, 0, 0], [0, -c, c], [0, c, c]]),
                                    abs=1e-15)
    assert ts.positions[0:2] == pytest.approx(np.array([[0, -0.30, 0], [0, 0.30, 0]]))
    assert ts.positions[2:4] == pytest.approx(0.30 * ts.axes[2:4], abs=1e-15)
    assert ts.rows == (0, 1, 2, 5)
    T = np.array([[1, 1, 0, 0], [0, 0, -c, c], [0, 0, c, c], [0.30, -0.30, 0, 0]])
    assert ts.configuration == pytest.approx(T, abs=1e-15)
    assert np.linalg.matrix_rank(ts.configuration) == 4
    # the four share one shaft model, written once
    assert all(d == ts.dynamics[0] for d in ts.dynamics) and ts.dynamics[0]['motor_kv'] == 33.0


@pytest.mark.parametrize('change,name,allowed', [
    ({'positon': [0.0, 0.0, 0.0]}, 'thrusters.1.positon', 'a known key: '),
    ({'direction': [1.0, 0.1, 0.0]}, 'thrusters.1.direction', 'a unit vector'),
    ({'direction': [0.0, 0.0]}, 'thrusters.1.direction', 'a list of 3 finite numbers'),
    ({'position': [0.0, math.nan, 0.0]}, 'thrusters.1.position', 'a list of 3 finite numbers'),
    ({'thrust_min': 0.0}, 'thrusters.1.thrust_min', '< 0.0'),
    ({'thrust_max': -5.0}, 'thrusters.1.thrust_max', '> 0.0'),
    ({'name': 'port'}, 'thrusters.1.name', 'a name no other thruster has'),
    ({'dynamics': 3.0}, 'thrusters.1.dynamics', 'a mapping'),
])
def test_a_bad_entry_is_an_error_naming_it_and_the_allowed_values(change, name, allowed):
    entries = [thruster('port', (0, -1, 0), (1, 0, 0)), thruster('starboard', (0, 1, 0), (1, 0, 0))]
    entries[1].update(change)
    with pytest.raises(ParameterError) as err:
        ThrusterSet(entries)
    assert err.value.name == name and allowed in str(err.value)


def test_a_misspelt_key_lists_the_keys_of_an_entry():
    entries = [thruster('port', (0, -1, 0), (1, 0, 0), thrust_maximum=90.0)]
    with pytest.raises(ParameterError, match='thrusters.0.thrust_maximum') as err:
        ThrusterSet(entries)
    for key in ('name', 'position', 'direction', 'thrust_min', 'thrust_max', 'dynamics'):
        assert key in err.value.allowed


@pytest.mark.parametrize('entries', [None, [], {'name': 'a'}, ['a']])
def test_something_other_than_a_list_of_entries_is_named(entries):
    with pytest.raises(ParameterError, match='thrusters'):
        ThrusterSet(entries)


def test_a_set_overridden_with_a_bad_entry_is_named_as_the_user_writes_it():
    thrusters = load_vessel_config('rov', path=PARAMS)['model']['thrusters']
    thrusters[3]['direction'] = [0.0, 1.0, 1.0]
    with pytest.raises(ParameterError) as err:
        Simulation.from_config('rov', overrides={'model.thrusters': thrusters})
    assert err.value.name == 'model.thrusters.3.direction'
