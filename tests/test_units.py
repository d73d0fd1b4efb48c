"""Source units become SI at load time, in one place."""
import math

import pytest

from vessel_sim.units import convert_tree, to_si


def test_conversions():
    assert to_si('1 ft') == pytest.approx(0.3048)
    assert to_si('1 kn') == pytest.approx(1852.0 / 3600.0)
    assert to_si('300 psi') == pytest.approx(2.0684e6, rel=1e-4)
    assert to_si('-4 deg') == pytest.approx(-4 * math.pi / 180)
    assert to_si('1 slug') == pytest.approx(14.5939, rel=1e-5)
    assert to_si('3860 lb/min') == pytest.approx(3860 * 4.4482216 / 60.0)
    assert to_si(2.5) == 2.5


def test_tree_and_errors():
    tree = convert_tree({'a': '2 ft', 'b': ['1 m', 3], 'c': {'d': 'text with words'}})
    assert tree['a'] == pytest.approx(0.6096)
    assert tree['b'] == [1.0, 3]
    assert tree['c']['d'] == 'text with words'
    with pytest.raises(ValueError, match='furlong'):
        to_si('3 furlong')
