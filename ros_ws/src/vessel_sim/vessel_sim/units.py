"""Unit conversion at load time: the one place where source units become SI.

Parameter files may keep a value in its source study's unit as a string "<number> <unit>",
e.g. "25.33 ft/s", "3860 lb/min", "300 psi", "-4 deg"; plain numbers are taken as SI already.
"""
import math
import re

# factor to SI for each accepted unit symbol
_FACTORS = {
    # length
    'm': 1.0, 'ft': 0.3048, 'in': 0.0254, 'nmi': 1852.0, 'km': 1000.0, 'cm': 0.01, 'mm': 0.001,
    # mass and force
    'kg': 1.0, 't': 1000.0, 'slug': 14.5939029, 'N': 1.0, 'kN': 1000.0, 'MN': 1.0e6,
    'lb': 4.4482216152605,      # pound-force (weights in the submarine thesis are forces)
    'lbm': 0.45359237,
    # time, speed, rates
    's': 1.0, 'min': 60.0, 'h': 3600.0, 'm/s': 1.0, 'ft/s': 0.3048, 'kn': 1852.0 / 3600.0,
    'kt': 1852.0 / 3600.0, 'ft/s^2': 0.3048, 'm/s^2': 1.0,
    'lb/min': 4.4482216152605 / 60.0, 'lb/s': 4.4482216152605,
    # angles
    'rad': 1.0, 'deg': math.pi / 180.0, 'rad/s': 1.0, 'deg/s': math.pi / 180.0,
    'rpm': 2.0 * math.pi / 60.0, 'rev/s': 2.0 * math.pi,
    '1/deg': 180.0 / math.pi,   # a slope per degree, e.g. a lift coefficient per flap degree
    # pressure, density, areas, volumes, inertias, power
    'Pa': 1.0, 'kPa': 1000.0, 'bar': 1.0e5, 'psi': 6894.757293168,
    'kg/m^3': 1.0, 'slug/ft^3': 515.378818,
    'm^2': 1.0, 'ft^2': 0.09290304, 'm^3': 1.0, 'ft^3': 0.028316846592,
    'kg m^2': 1.0, 'slug ft^2': 1.3558179483314,
    'W': 1.0, 'kW': 1000.0, 'hp': 745.69987158227, 'HP': 735.49875,  # HP: metric horsepower
    'N m': 1.0, 'lb ft': 1.3558179483314,
    '1': 1.0,
}

_PATTERN = re.compile(r'^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s+(\S.*?)\s*$')


def to_si(value):
    """Convert "<number> <unit>" to an SI float; numbers pass through; anything else is returned."""
    if isinstance(value, str):
        m = _PATTERN.match(value)
        if m and m.group(2) in _FACTORS:
            return float(m.group(1)) * _FACTORS[m.group(2)]
        if m:
            raise ValueError(f"unknown unit '{m.group(2)}' in '{value}'")
    return value


def convert_tree(tree):
    """Recursively convert every unit string in a nested dict/list loaded from YAML."""
    if isinstance(tree, dict):
        return {k: convert_tree(v) for k, v in tree.items()}
    if isinstance(tree, list):
        return [convert_tree(v) for v in tree]
    return to_si(tree)
