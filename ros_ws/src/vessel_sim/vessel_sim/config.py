"""Vessel parameter files: locate, load, apply overrides, convert units. No ROS imports.

A vessel's file (its manifest's `params`, vessel_sim/registry.py: params/<vessel>.yaml for this
package's vessels) has the sections `model` (passed to the model class),
`sensors` (one entry per emulated sensor) and optionally `environment` and `initial` defaults.
Overrides are flat dotted keys, e.g. {'model.mass_surge': 110.0, 'sensors.imu.rate': 50}.
"""
import copy
import os

import yaml

from .parameters import ParameterError
from .registry import path_of, vessel as manifest
from .units import convert_tree

_SOURCE_PARAMS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'params')


def params_dir():
    """The installed share/vessel_sim/params, or the source tree's when run as a library."""
    try:
        from ament_index_python.packages import get_package_share_directory
        installed = os.path.join(get_package_share_directory('vessel_sim'), 'params')
        if os.path.isdir(installed):
            return installed
    except Exception:  # not installed (library use from a source checkout)
        pass
    return _SOURCE_PARAMS


def load_yaml(path):
    with open(path) as f:
        data = yaml.safe_load(f) or {}
    if not isinstance(data, dict):
        raise ValueError(f"{path}: expected a mapping at the top level")
    return data


SECTIONS = ('model', 'sensors', 'environment', 'initial')


def load_vessel_config(vessel, path=None, overrides=None):
    """Load a vessel's parameter file, apply dotted overrides, convert unit strings to SI.

    The vessel's own file (its manifest's) is the schema of its model: a model key that
    it does not have, in another file or in an override (`model.inertia_sway2`), is an error
    naming it. Sensors, the environment and the initial state check their own keys."""
    default = path_of(manifest(vessel).params, params_dir())
    path = path or default
    if not os.path.isfile(path):
        raise FileNotFoundError(f"no parameter file for vessel '{vessel}': {path}")
    tree = load_yaml(path)
    schema = tree if path == default else load_yaml(default)
    name = os.path.basename(default)     # named in an unknown key's error
    for key in tree:
        if key not in SECTIONS:
            raise ParameterError(key, tree[key], 'a section of a parameter file: ' +
                                 ', '.join(SECTIONS))
    for key in (tree.get('model') or {}):
        _known(schema, ['model', key], f'model.{key}', tree['model'][key], name)
    for key, value in (overrides or {}).items():
        if key.split('.')[0] not in SECTIONS:
            raise ParameterError(key, value, 'model.*, sensors.*, environment.* or initial.*')
        if key.startswith('model.'):
            _known(schema, key.split('.'), key, value, name)
        set_dotted(tree, key, value)
    return convert_tree(tree)


def _known(schema, parts, name, value, schema_file):
    node = schema
    for i, part in enumerate(parts):
        if not isinstance(node, dict) or part not in node:
            keys = sorted(node) if isinstance(node, dict) else []
            raise ParameterError(name, value, f'a key of {".".join(parts[:i]) or "the file"} '
                                 f'in {schema_file} ({", ".join(map(str, keys[:12]))}'
                                 f'{", ..." if len(keys) > 12 else ""})')
        node = node[part]


def set_dotted(tree, key, value):
    """tree['a']['b'] = value for key 'a.b', creating dicts on the way."""
    parts = key.split('.')
    node = tree
    for p in parts[:-1]:
        if not isinstance(node.get(p), dict):
            node[p] = {}
        node = node[p]
    node[parts[-1]] = copy.deepcopy(value)
