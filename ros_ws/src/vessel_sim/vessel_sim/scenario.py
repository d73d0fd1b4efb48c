"""Scenario files: load, apply `--set` overrides, validate, and derive each process's arguments.
No ROS imports (the runner in tools/run.py starts the processes). Format: README "Scenarios".
"""
import copy
import json
import os

import yaml

from .models.base import ParameterError

_SOURCE_SCENARIOS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                 'scenarios')

DEFAULTS = {'mode': 'lockstep', 'rate': 1.0, 'seed': 0, 'control_rate': 10.0,
            'lockstep_topics': [], 'model': {}, 'sensors': {}, 'initial': {}, 'environment': {},
            'nodes': [], 'setpoints': [], 'commands': [], 'state_rate': 50.0}


def scenarios_dir():
    try:
        from ament_index_python.packages import get_package_share_directory
        installed = os.path.join(get_package_share_directory('vessel_sim'), 'scenarios')
        if os.path.isdir(installed):
            return installed
    except Exception:  # library use from a source checkout
        pass
    return _SOURCE_SCENARIOS


def list_scenarios():
    out = {}
    for f in sorted(os.listdir(scenarios_dir())):
        if f.endswith('.yaml'):
            with open(os.path.join(scenarios_dir(), f)) as fh:
                out[f[:-5]] = (yaml.safe_load(fh) or {}).get('description', '')
    return out


def load_scenario(name_or_path, sets=()):
    """Load by name (from the scenarios directory) or path; `sets` are 'key=value' strings with
    YAML values, applied as dotted paths (numeric parts index lists: nodes.0.parameters.mode)."""
    path = name_or_path if os.path.isfile(name_or_path) else \
        os.path.join(scenarios_dir(), name_or_path + '.yaml')
    if not os.path.isfile(path):
        raise FileNotFoundError(f"no scenario '{name_or_path}' (see scripts/run --list)")
    with open(path) as f:
        scenario = yaml.safe_load(f) or {}
    merged = copy.deepcopy(DEFAULTS)
    merged.update(scenario)
    merged['name'] = os.path.basename(path)[:-5]
    for item in sets:
        if '=' not in item:
            raise ParameterError('--set', item, 'key=value')
        key, text = item.split('=', 1)
        _set_path(merged, key.strip(), yaml.safe_load(text))
    validate(merged)
    return merged


def _set_path(tree, key, value):
    parts = key.split('.')
    node = tree
    for p in parts[:-1]:
        if isinstance(node, list):
            node = node[int(p)]
        else:
            if not isinstance(node.get(p), (dict, list)):
                node[p] = {}
            node = node[p]
    if isinstance(node, list):
        node[int(parts[-1])] = value
    else:
        node[parts[-1]] = value


def validate(s):
    from .models import MODELS
    if s.get('vessel') not in MODELS:
        raise ParameterError('vessel', s.get('vessel'), 'one of ' + ', '.join(sorted(MODELS)))
    for key in ('duration', 'control_rate', 'rate', 'state_rate'):
        v = s.get(key)
        if not isinstance(v, (int, float)) or not v > 0:
            raise ParameterError(key, v, '> 0')
    if s['mode'] not in ('lockstep', 'realtime'):
        raise ParameterError('mode', s['mode'], 'lockstep or realtime')


def namespace(s):
    return s.get('namespace') or '/' + s['vessel']


def _flatten(prefix, tree, out):
    for k, v in tree.items():
        if isinstance(v, dict):
            _flatten(f'{prefix}{k}.', v, out)
        else:
            out[f'{prefix}{k}'] = v
    return out


def ros_value(v):
    """A parameter value as `-p name:=value` text (YAML, which ROS parses)."""
    if isinstance(v, bool):
        return 'true' if v else 'false'
    if isinstance(v, dict) or (isinstance(v, list) and any(isinstance(x, (dict, list))
                                                           for x in v)):
        text = json.dumps(v)   # nested: as quoted YAML text, which the plant parses
        return "'" + text.replace("'", "''") + "'"
    if isinstance(v, list):
        return json.dumps(v)
    if isinstance(v, str):   # quoted, so rcl keeps YAML/JSON text as a string
        return "'" + v.replace("'", "''") + "'"
    return str(v)


def plant_parameters(s):
    """Parameters of the plant process for this scenario (name -> value)."""
    p = {'vessel': s['vessel'], 'mode': s['mode'], 'rate': float(s['rate']),
         'seed': int(s['seed']), 'duration': float(s['duration']),
         'state_rate': float(s['state_rate']),
         'lockstep_topics': ','.join(s['lockstep_topics']),
         'lockstep_period': 1.0 / float(s['control_rate'])}
    if s.get('dt'):
        p['dt'] = float(s['dt'])
    if s['environment']:
        p['environment'] = json.dumps(s['environment'])
    if s['commands']:
        p['command_timeline'] = json.dumps(s['commands'])
    _flatten('model.', s['model'], p)
    _flatten('sensors.', s['sensors'], p)
    _flatten('initial.', s['initial'], p)
    return p


def node_parameters(s, node):
    p = {'rate': float(s['control_rate'])}
    p.update(node.get('parameters') or {})
    return p
