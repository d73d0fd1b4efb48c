"""A campaign's cases: the product of its seeds and grid values, with random draws seeded from
the case (a rerun draws the same values), each case a list of `scripts/run --set` overrides.

    scenario: hydrofoil_pw2_irregular_sea
    seeds: 1-100                       # or [1, 2, 5] or 7
    grid: {nodes.0.parameters.mode: [platform, nagara1974]}
    random: {environment.current.speed: uniform(0.0, 0.5)}
    set: {duration: 60.0}
    library: true
    case_timeout: 600
"""
import dataclasses
import hashlib
import itertools
import json
import math
import re

import numpy as np
import yaml

from ..parameters import ParameterError, ParamReader

_DIST = re.compile(r'^\s*(uniform|normal|choice)\s*\((.*)\)\s*$')
SPEC_KEYS = {'scenario', 'seeds', 'grid', 'random', 'set', 'library', 'case_timeout',
             'keep_bags', 'description'}


def parse_seeds(text):
    """'1-100', '1,2,5', '7' or a list -> sorted list of ints >= 0."""
    if isinstance(text, int) and not isinstance(text, bool):
        items = [text]
    elif isinstance(text, list):
        items = text
    else:
        items = []
        for part in str(text).split(','):
            part = part.strip()
            m = re.fullmatch(r'(\d+)-(\d+)', part)
            if m:
                items.extend(range(int(m.group(1)), int(m.group(2)) + 1))
            elif part.isdigit():
                items.append(int(part))
            else:
                raise ParameterError('seeds', text, "'1-100', '1,2,5' or a list of integers")
    if not items or not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0
                            for s in items):
        raise ParameterError('seeds', text, 'integers >= 0')
    return sorted(set(items))


def parse_distribution(key, text):
    """'uniform(a, b)', 'normal(mu, sigma)', 'choice(a, b, ...)' -> (kind, args)."""
    m = _DIST.match(str(text))
    if not m:
        raise ParameterError(f'random.{key}', text, 'uniform(a, b), normal(mu, sigma) or '
                                                     'choice(a, b, ...)')
    kind, body = m.groups()
    try:
        args = [yaml.safe_load(a) for a in body.split(',')] if body.strip() else []
    except yaml.YAMLError:
        raise ParameterError(f'random.{key}', text, 'arguments as YAML values') from None
    numeric = all(isinstance(a, (int, float)) and not isinstance(a, bool) for a in args)
    if kind == 'uniform' and not (len(args) == 2 and numeric and args[0] <= args[1]):
        raise ParameterError(f'random.{key}', text, 'uniform(a, b) with a <= b')
    if kind == 'normal' and not (len(args) == 2 and numeric and args[1] >= 0):
        raise ParameterError(f'random.{key}', text, 'normal(mu, sigma) with sigma >= 0')
    if kind == 'choice' and not args:
        raise ParameterError(f'random.{key}', text, 'choice(a, b, ...) with a value at least')
    return kind, args


def draw(kind, args, rng):
    if kind == 'uniform':
        return float(rng.uniform(args[0], args[1]))
    if kind == 'normal':
        return float(rng.normal(args[0], args[1]))
    return args[int(rng.integers(len(args)))]


def _value_text(v):
    """A --set value as YAML text that reads back to it (floats exactly; YAML 1.1 reads an
    exponent without a point, 1e-17, as a string)."""
    if isinstance(v, float):
        if not math.isfinite(v):
            return '.nan' if math.isnan(v) else ('.inf' if v > 0 else '-.inf')
        text = repr(v)
        return text.replace('e', '.0e') if 'e' in text and '.' not in text else text
    return json.dumps(v) if v is None or isinstance(v, (bool, list, dict)) else str(v)


@dataclasses.dataclass
class Case:
    index: int
    seed: int
    parameters: dict          # grid and random values, by --set key
    sets: list                # every --set of the case, in order

    def key(self, scenario, library):
        """A name that depends only on what the case runs (its results can be reused)."""
        text = json.dumps([scenario, self.sets, bool(library)], sort_keys=True)
        return f'{self.index:05d}-{hashlib.sha1(text.encode()).hexdigest()[:10]}'


@dataclasses.dataclass
class Campaign:
    scenario: str
    seeds: list
    grid: dict = dataclasses.field(default_factory=dict)        # key -> [values]
    random: dict = dataclasses.field(default_factory=dict)      # key -> (kind, args)
    sets: dict = dataclasses.field(default_factory=dict)        # key -> value
    library: bool = False
    case_timeout: float = 0.0
    keep_bags: bool = False
    description: str = ''

    @property
    def parameter_keys(self):
        return list(self.grid) + list(self.random)

    def cases(self):
        combos = list(itertools.product(*self.grid.values())) if self.grid else [()]
        out = []
        for seed in self.seeds:
            for combo in combos:
                params = dict(zip(self.grid, combo))
                words = json.dumps([seed, params], sort_keys=True).encode()
                for key, (kind, args) in self.random.items():
                    digest = hashlib.sha256(words + key.encode()).digest()
                    rng = np.random.default_rng(int.from_bytes(digest[:8], 'little'))
                    params[key] = draw(kind, args, rng)
                sets = [f'{k}={_value_text(v)}' for k, v in self.sets.items()]
                sets += [f'seed={seed}'] + [f'{k}={_value_text(v)}' for k, v in params.items()]
                out.append(Case(len(out), seed, params, sets))
        return out


def from_mapping(m, path='campaign'):
    unknown = sorted(set(m) - SPEC_KEYS)
    if unknown:
        raise ParameterError(unknown[0], m[unknown[0]], 'one of ' + ', '.join(sorted(SPEC_KEYS)))
    if not isinstance(m.get('scenario'), str):
        raise ParameterError('scenario', m.get('scenario'), 'a scenario name or file')
    grid = m.get('grid') or {}
    if not isinstance(grid, dict) or not all(isinstance(v, list) and v for v in grid.values()):
        raise ParameterError('grid', grid, 'a mapping of keys to non-empty lists of values')
    rand = m.get('random') or {}
    if not isinstance(rand, dict):
        raise ParameterError('random', rand, 'a mapping of keys to distributions')
    sets = m.get('set') or {}
    if not isinstance(sets, dict):
        raise ParameterError('set', sets, 'a mapping of keys to values')
    clash = (set(grid) & set(rand)) | ((set(grid) | set(rand)) & (set(sets) | {'seed'}))
    if clash:
        key = sorted(clash)[0]
        raise ParameterError(key, None, 'a key given once (grid, random, set or seeds)')
    timeout = ParamReader(m).number('case_timeout', 0.0, low=0.0)    # [s], 0: none
    return Campaign(scenario=m['scenario'], seeds=parse_seeds(m.get('seeds', '1')),
                    grid=dict(grid), random={k: parse_distribution(k, v) for k, v in rand.items()},
                    sets=dict(sets), library=bool(m.get('library', False)),
                    case_timeout=float(timeout), keep_bags=bool(m.get('keep_bags', False)),
                    description=str(m.get('description', '')))


def parse_assignments(items, what, split_values=False):
    """['KEY=V', ...] -> {KEY: value} (YAML values; grid: comma-separated lists)."""
    out = {}
    for item in items:
        key, sep, text = item.partition('=')
        if not sep or not key.strip():
            raise ParameterError(what, item, 'KEY=VALUE')
        if split_values:
            try:
                out[key.strip()] = [yaml.safe_load(v) for v in text.split(',')]
            except yaml.YAMLError:
                raise ParameterError(f'{what} {key}', text, 'comma-separated YAML values') from None
        elif what == '--random':
            out[key.strip()] = text
        else:
            try:
                out[key.strip()] = yaml.safe_load(text)
            except yaml.YAMLError:
                raise ParameterError(f'{what} {key}', text, 'a YAML value') from None
    return out
