"""Campaign cases (vessel_sim/campaign/spec.py): the product of seeds and grid, random draws
seeded from the case, every case a list of --set overrides, bad specs named."""
import pytest

from vessel_sim.campaign.spec import from_mapping, parse_seeds
from vessel_sim.parameters import ParameterError


def test_seeds_ranges_and_lists():
    assert parse_seeds('1-4') == [1, 2, 3, 4]
    assert parse_seeds('7, 2,2') == [2, 7]
    assert parse_seeds([3, 1]) == [1, 3] and parse_seeds(5) == [5]
    for bad in ('a-b', '-1', [], [1.5]):
        with pytest.raises(ParameterError, match='seeds'):
            parse_seeds(bad)


def test_cases_are_the_product_of_seeds_and_grid_with_reproducible_draws():
    spec = {'scenario': 'rov_station_keeping', 'seeds': '1-3',
            'grid': {'environment.current.speed': [0.1, 0.3], 'nodes.0.parameters.rate': [5.0]},
            'random': {'environment.current.direction': 'uniform(0.0, 3.14)',
                       'initial.down': 'choice(4.0, 6.0)'},
            'set': {'duration': 20.0}}
    cases = from_mapping(spec).cases()
    assert len(cases) == 3 * 2
    assert {(c.seed, c.parameters['environment.current.speed']) for c in cases} == \
        {(s, v) for s in (1, 2, 3) for v in (0.1, 0.3)}
    for c in cases:
        assert 0.0 <= c.parameters['environment.current.direction'] <= 3.14
        assert c.parameters['initial.down'] in (4.0, 6.0)
        assert c.sets[0] == 'duration=20.0' and f'seed={c.seed}' in c.sets
        assert f"environment.current.direction={c.parameters['environment.current.direction']!r}" \
            in c.sets
    # a rerun draws the same values; another case draws others
    again = from_mapping(spec).cases()
    assert [c.parameters for c in again] == [c.parameters for c in cases]
    assert len({c.parameters['environment.current.direction'] for c in cases}) == len(cases)
    keys = [c.key('rov_station_keeping', True) for c in cases]
    assert len(set(keys)) == len(keys) and keys == [c.key('rov_station_keeping', True)
                                                   for c in again]
    assert keys != [c.key('rov_station_keeping', False) for c in cases]


@pytest.mark.parametrize('spec, needle', [
    ({'scenario': 'x', 'sweep': {}}, "'sweep'"),
    ({'scenario': 'x', 'grid': {'a': []}}, "'grid'"),
    ({'scenario': 'x', 'random': {'a': 'gauss(0, 1)'}}, "'random.a'"),
    ({'scenario': 'x', 'random': {'a': 'uniform(2, 1)'}}, 'a <= b'),
    ({'scenario': 'x', 'grid': {'seed': [1, 2]}}, "'seed'"),
    ({'scenario': 'x', 'grid': {'a': [1]}, 'set': {'a': 2}}, "'a'"),
    ({'scenario': 'x', 'case_timeout': -1}, "'case_timeout'"),
])
def test_bad_specs_name_the_key(spec, needle):
    with pytest.raises(ParameterError) as err:
        from_mapping(spec).cases()
    assert needle in str(err.value)


def test_every_value_reaches_the_run_as_it_was_given():
    """A case's --set text reads back (as scripts/run reads it, YAML) to the value given: null,
    booleans, floats, lists and strings alike."""
    import yaml
    given = {'plots': None, 'model.publish_tf': False, 'duration': 30.0, 'initial.down': 5,
             'nodes.0.parameters.mode': 'platform', 'environment.current.speed': 1e-17,
             'model.tether_surface_north': [1.0, 2.0]}
    case = from_mapping({'scenario': 'x', 'seeds': 1, 'set': given}).cases()[0]
    back = dict(s.split('=', 1) for s in case.sets)
    assert {k: yaml.safe_load(back[k]) for k in given} == given
