"""Scenario files: load, apply `--set` overrides, check every key, and normalise to a world of
vessels; derive each process's parameters. No ROS imports (tools/run.py starts the processes).
Format: README "Scenarios".

A scenario describes one world: the world-level keys (duration, seed, mode, rate, environment,
control_rate) and either the keys of a single vessel at the top level (the single-vessel format)
or a list `vessels:` of vessel entries, each named (its namespace).
"""
import copy
import json
import os

import yaml

from .models.base import ParameterError

_SOURCE_SCENARIOS = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                                 'scenarios')

WORLD_DEFAULTS = {'description': '', 'duration': None, 'seed': 0, 'mode': 'lockstep', 'rate': 1.0,
                  'control_rate': 10.0, 'environment': {}, 'replay_of': None}
VESSEL_DEFAULTS = {'name': None, 'vessel': None, 'initial': {}, 'model': {}, 'sensors': {},
                   'nodes': [], 'setpoints': [], 'commands': [], 'metrics': None, 'plots': None,
                   'dt': None, 'state_rate': None, 'command_timeout': None}
# vessel keys a world of several may also set at its level: they apply to every vessel whose
# own entry does not set them (model and sensors key by key)
SHARED_KEYS = ('plots', 'metrics', 'model', 'sensors')
NODE_KEYS = {'package', 'executable', 'name', 'parameters'}
SETPOINT_KEYS = {'t', 'topic', 'type', 'fields'}
COMMAND_KEYS = {'t', 'topic', 'type', 'fields'}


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
    """The normalised world of a scenario file (by name from the scenarios directory, or a
    path). `sets` are 'key=value' strings with YAML values, applied to the file's own keys
    (dotted paths; numeric parts index lists: nodes.0.parameters.mode, vessels.1.initial.north)
    before anything is checked. In a world of several vessels, a set of one of SHARED_KEYS
    (plots=null, model.x=...) applies to every vessel, before the sets of one vessel's keys."""
    path = name_or_path if os.path.isfile(name_or_path) else \
        os.path.join(scenarios_dir(), name_or_path + '.yaml')
    if not os.path.isfile(path):
        raise FileNotFoundError(f"no scenario '{name_or_path}' (see scripts/run --list)")
    with open(path) as f:
        try:
            raw = yaml.safe_load(f) or {}
        except yaml.YAMLError as e:
            raise ParameterError('scenario', path, f'YAML ({" ".join(str(e).split())})') from None
    if not isinstance(raw, dict):
        raise ParameterError('scenario', path, 'a mapping of keys')
    parsed = [_assignment(item) for item in sets]
    entries = raw.get('vessels') if isinstance(raw.get('vessels'), list) else None
    if entries is not None:     # a world's vessel keys first, for every vessel; then the rest
        for key, value in parsed:
            if key.split('.')[0] in SHARED_KEYS:
                for i in range(len(entries)):
                    _set_path(raw, f'vessels.{i}.{key}', copy.deepcopy(value))
        parsed = [(k, v) for k, v in parsed if k.split('.')[0] not in SHARED_KEYS]
    for key, value in parsed:
        _set_path(raw, key, value)
    name = raw.pop('name', None) or os.path.basename(path)[:-5]
    world = normalise(raw)
    world['name'] = name
    return world


def _assignment(item):
    """'key=value' -> (key, value read as YAML)."""
    key, sep, text = item.partition('=')
    if not sep or not key.strip():
        raise ParameterError('--set', item, 'key=value')
    try:
        return key.strip(), yaml.safe_load(text)
    except yaml.YAMLError:
        raise ParameterError(key.strip(), text, 'a YAML value') from None


def normalise(raw):
    """A world {world keys..., vessels: [vessel entries]} from either format, every key
    checked (an unknown key is an error naming it)."""
    raw = copy.deepcopy(raw)
    world = copy.deepcopy(WORLD_DEFAULTS)
    for key in WORLD_DEFAULTS:
        if key in raw:
            world[key] = raw.pop(key)
    if 'vessels' in raw:
        entries = raw.pop('vessels')
        if not isinstance(entries, list) or not entries:
            raise ParameterError('vessels', entries, 'a non-empty list of vessel entries')
        shared = {k: raw.pop(k) for k in SHARED_KEYS if k in raw}
        if raw:
            key = sorted(raw)[0]
            raise ParameterError(key, raw[key], 'a world key (' + ', '.join(WORLD_DEFAULTS) +
                                 '), one for every vessel (' + ', '.join(SHARED_KEYS) +
                                 ') or one in an entry of vessels')
        vessels = [_vessel(_with_shared(e, shared), f'vessels.{i}')
                   for i, e in enumerate(entries)]
    else:
        ns = raw.pop('namespace', None)
        vessel = _vessel(raw, '')
        vessel['name'] = (ns or vessel['vessel']).strip('/')
        vessels = [vessel]
    names = [v['name'] for v in vessels]
    for i, n in enumerate(names):
        if names.index(n) != i:
            raise ParameterError(f'vessels.{i}.name', n, 'a name no other vessel has')
    world['vessels'] = vessels
    _check_world(world)
    return world


def _with_shared(entry, shared):
    """A vessel entry with the world-level values of SHARED_KEYS it does not set itself."""
    if not isinstance(entry, dict):
        return entry
    out = dict(entry)
    for key, value in shared.items():
        if key in ('model', 'sensors'):
            if not isinstance(value, dict):
                raise ParameterError(key, value, 'a mapping')
            out[key] = _merged(value, entry.get(key) or {})
        else:
            out.setdefault(key, value)
    return out


def _merged(base, own):
    """`base` updated by `own`, nested mappings key by key (own wins)."""
    out = copy.deepcopy(base)
    for k, v in own.items():
        out[k] = _merged(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) \
            else v
    return out


def _vessel(entry, path):
    if not isinstance(entry, dict):
        raise ParameterError(path or 'scenario', entry, 'a mapping of vessel keys')
    prefix = f'{path}.' if path else ''
    v = copy.deepcopy(VESSEL_DEFAULTS)
    for key, value in entry.items():
        if key not in VESSEL_DEFAULTS or (not path and key == 'name'):
            allowed = sorted(set(VESSEL_DEFAULTS) - ({'name'} if not path else set()))
            world = '' if path else ', '.join(list(WORLD_DEFAULTS) + ['namespace', 'vessels'])
            raise ParameterError(prefix + str(key), value, 'one of ' + ', '.join(allowed) +
                                 (f' (or a world key: {world})' if world else ''))
        v[key] = value
    from .registry import vessel
    vessel(v['vessel'], prefix + 'vessel')
    if path and (not isinstance(v['name'], str) or not v['name'].strip('/') or
                 '/' in v['name'].strip('/')):
        raise ParameterError(prefix + 'name', v['name'], 'a namespace name such as rov1')
    if path:
        v['name'] = v['name'].strip('/')
    for key in ('initial', 'model', 'sensors'):
        if not isinstance(v[key], dict):
            raise ParameterError(prefix + key, v[key], 'a mapping')
    for key, keys in (('nodes', NODE_KEYS), ('setpoints', SETPOINT_KEYS),
                      ('commands', COMMAND_KEYS)):
        if not isinstance(v[key], list):
            raise ParameterError(prefix + key, v[key], 'a list')
        for i, item in enumerate(v[key]):
            if not isinstance(item, dict):
                raise ParameterError(f'{prefix}{key}.{i}', item, 'a mapping')
            for k in item:
                if k not in keys:
                    raise ParameterError(f'{prefix}{key}.{i}.{k}', item[k],
                                         'one of ' + ', '.join(sorted(keys)))
    for i, n in enumerate(v['nodes']):
        if not n.get('package') or not n.get('executable'):
            raise ParameterError(f'{prefix}nodes.{i}', n, 'a package and an executable')
    for key in ('dt', 'state_rate', 'command_timeout'):
        value = v[key]
        if value is not None and (isinstance(value, bool) or not isinstance(value, (int, float))
                                  or not value > 0):
            raise ParameterError(prefix + key, value, '> 0')
    return v


def _check_world(w):
    for key in ('duration', 'control_rate', 'rate'):
        v = w[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0:
            raise ParameterError(key, v, '> 0')
    if isinstance(w['seed'], bool) or not isinstance(w['seed'], int) or w['seed'] < 0:
        raise ParameterError('seed', w['seed'], 'an integer >= 0')
    if w['mode'] not in ('lockstep', 'realtime'):
        raise ParameterError('mode', w['mode'], 'lockstep or realtime')
    if not isinstance(w['environment'], dict):
        raise ParameterError('environment', w['environment'], 'a mapping')


def _set_path(tree, key, value):
    parts = key.split('.')
    node = tree
    for i, p in enumerate(parts[:-1]):
        if isinstance(node, list):
            node = node[_index(parts, i, node)]
        else:
            if not isinstance(node.get(p), (dict, list)):
                node[p] = {}
            node = node[p]
    if isinstance(node, list):
        node[_index(parts, len(parts) - 1, node)] = value
    else:
        node[parts[-1]] = value


def _index(parts, i, items):
    try:
        index = int(parts[i])
        items[index]
    except (ValueError, IndexError):
        raise ParameterError('.'.join(parts[:i + 1]), parts[i],
                             f'an index below {len(items)}') from None
    return index


def to_file(world):
    """The world as a scenario file (the single-vessel format for one vessel, so that `--set`
    paths read as in the file it came from)."""
    keep = {k: v for k, v in world.items() if k not in ('vessels', 'name') and v is not None}
    if len(world['vessels']) > 1:
        return {**keep, 'vessels': [{k: v for k, v in x.items() if v is not None}
                                    for x in world['vessels']]}
    v = world['vessels'][0]
    flat = {k: x for k, x in v.items() if k != 'name' and x is not None}
    if v['name'] != v['vessel']:
        flat['namespace'] = '/' + v['name']
    return {**keep, **flat}


def namespace(vessel):
    return '/' + vessel['name']


def topic_name(ns, topic):
    """A topic as resolved in namespace `ns` (an absolute one stays as it is)."""
    return topic if topic.startswith('/') else f'{ns.rstrip("/")}/{topic}'


def vessel_view(world, vessel):
    """What a metrics or plot function of one vessel reads: the world's keys with the vessel's,
    and its namespace."""
    view = {k: v for k, v in world.items() if k != 'vessels'}
    view.update(vessel)
    view['namespace'] = namespace(vessel)
    return view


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


def param_value(v):
    """A value as a ROS parameter can hold it: nested structures as JSON text (the plant reads
    such text as YAML)."""
    if isinstance(v, dict) or (isinstance(v, list) and any(isinstance(x, (dict, list))
                                                           for x in v)):
        return json.dumps(v)
    return v


def world_parameters(w, participants=()):
    """Parameters of the plant's world node (`/plant`)."""
    return {'vessels': [v['name'] for v in w['vessels']], 'mode': w['mode'],
            'rate': float(w['rate']), 'seed': int(w['seed']), 'duration': float(w['duration']),
            'environment': json.dumps(w['environment']), 'participants': list(participants),
            'lockstep_period': 1.0 / float(w['control_rate'])}


def vessel_parameters(v, ros=True):
    """Parameters of a vessel's plant node (`/<name>/plant`); `ros`: as ROS parameters can hold
    them (nested values as text), else as they are (the library loop reads them directly)."""
    value_of = param_value if ros else _same
    p = {'vessel': v['vessel']}
    for key in ('dt', 'state_rate', 'command_timeout'):
        if v[key] is not None:
            p[key] = float(v[key])
    if v['commands']:
        p['command_timeline'] = json.dumps(v['commands']) if ros else v['commands']
    for prefix in ('model', 'sensors', 'initial'):
        for k, value in _flatten(prefix + '.', v[prefix], {}).items():
            p[k] = value_of(value)
    return p


def node_parameters(world, node, vessel):
    """Parameters of a law's node of `vessel`, as ROS parameters hold them (in the graph and
    the library loop alike: a law reads the same values wherever it runs): the rate, the
    vessel it runs for (Law.vessel_config binds to it) and, in a world of several vessels, the
    prefix of the frames it names, as the plant's."""
    p = {'rate': float(world['control_rate']), 'vessel': vessel['vessel']}
    if len(world['vessels']) > 1:
        p['frame_prefix'] = vessel['name'] + '/'
    p.update(node.get('parameters') or {})
    return {k: param_value(v) for k, v in p.items()}


def _same(v):
    return v


def node_name(node):
    return node.get('name') or node['executable']
