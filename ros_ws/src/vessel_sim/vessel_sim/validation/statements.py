"""The validation statements (ros_ws/src/vessel_sim/validation/<vessel>.yaml, schema in its
README.md): loading, checking, selection by `--only`, values with units, and the runs the rows
need. No ROS.

A row that may fail or is lost names its cause: `source-inconsistent` (the source contradicts
itself; its `sibling` row computes the figure from the source's own equations and is judged on
it), `substitute` (the source's data are lost; the `substitute` that stands in and its `docs`
anchor), `model-departure` (a documented limit of the model, its `docs` anchor) or `open` (not
yet explained); each with its `evidence`."""
import fnmatch
import math
import os
import re

import yaml

from .. import registry
from ..parameters import ParameterError, ParamReader
from ..units import to_si

ROW_KEYS = {'id', 'statement', 'source', 'scenario', 'set', 'measure', 'expected', 'tolerance',
            'reason', 'lost', 'stand_in', 'cause'}
CAUSES = ('source-inconsistent', 'substitute', 'model-departure', 'open')
# the keys each cause needs beyond its kind and evidence
CAUSE_NEEDS = {'source-inconsistent': {'sibling'}, 'substitute': {'substitute', 'docs'},
               'model-departure': {'docs'}, 'open': set()}
CAUSE_KEYS = {'kind', 'evidence', 'sibling', 'substitute', 'docs'}
MEASURE_KEYS = {'key', 'extractor', 'args', 'unit', 'default', 'minus', 'plus', 'ratio'}
COMBINE = ('minus', 'plus', 'ratio')
TOLERANCE_KEYS = {'abs', 'rel', 'min', 'max'}
_VALUE = re.compile(r'^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s+(\S.*?)\s*$')


def data_dir():
    """The statement files beside the package's source (the build tree links to it), or the
    directory VESSEL_VALIDATION_DATA names (tests)."""
    if os.environ.get('VESSEL_VALIDATION_DATA'):
        return os.environ['VESSEL_VALIDATION_DATA']
    here = os.path.dirname(os.path.realpath(__file__))
    return os.path.join(os.path.dirname(os.path.dirname(here)), 'validation')


def vessels():
    """The vessels with validation rows (their manifests' `statements`), in registry order."""
    return [name for name, manifest in registry.vessels().items() if manifest.statements]


def load_rows(directory=None):
    """Every row of every vessel file, in file order, each with its `vessel`."""
    directory = directory or data_dir()
    rows, seen = [], set()
    for vessel in vessels():
        path = registry.path_of(registry.vessel(vessel).statements, directory)
        with open(path) as f:
            doc = yaml.safe_load(f) or {}
        for i, row in enumerate(doc.get('rows') or []):
            check_row(row, f'{os.path.basename(path)} row {i + 1}')
            if row['id'] in seen:
                raise ParameterError('id', row['id'], 'unique across the statement files')
            seen.add(row['id'])
            rows.append(dict(row, vessel=vessel))
    check_siblings(rows)
    return rows


def sibling(row):
    """The id of the row a source-inconsistent row is judged against, else None."""
    cause = row.get('cause') or {}
    return cause.get('sibling') if cause.get('kind') == 'source-inconsistent' else None


def check_siblings(rows):
    """Every sibling is another row of the files, and following siblings ends (no cycle)."""
    by_id = {r['id']: r for r in rows}
    for r in rows:
        chain, at = [r['id']], sibling(r)
        while at is not None:
            if at not in by_id:
                raise ParameterError(f"{r['id']}: cause.sibling", at, 'the id of another row')
            if at in chain:
                raise ParameterError(f"{r['id']}: cause.sibling", ' -> '.join(chain + [at]),
                                     'a chain of siblings that ends (no cycle)')
            chain.append(at)
            at = sibling(by_id[at])


def check_row(row, where):
    """A row's keys and values, or a one-line error naming them."""
    def bad(key, value, allowed):
        raise ParameterError(f'{where}: {key}', value, allowed)
    if not isinstance(row, dict):
        bad('row', row, 'a mapping')
    for key in sorted(set(row) - ROW_KEYS):
        bad(key, row[key], 'one of ' + ', '.join(sorted(ROW_KEYS)))
    reader = _RowReader(row, where)
    for key in ('id', 'statement', 'reason'):
        reader.string(key, None)
    src = row.get('source')
    if not isinstance(src, dict) or not str(src.get('docs', '')).startswith('docs/') \
            or not src.get('section'):
        bad('source', src, "{docs: docs/<page>.md#<anchor>, section: <the source's place>}")
    m = row.get('measure')
    if not isinstance(m, dict) or ('key' in m) == ('extractor' in m) or 'unit' not in m:
        bad('measure', m, 'a key or an extractor (not both) and a unit')
    for key in sorted(set(m) - MEASURE_KEYS):
        bad(f'measure.{key}', m[key], 'one of ' + ', '.join(sorted(MEASURE_KEYS)))
    if sum(k in m for k in COMBINE) > 1:
        bad('measure', m, f'at most one of {", ".join(COMBINE)}')
    if 'extractor' in m and not isinstance(m.get('args', {}), dict):
        bad('measure.args', m.get('args'), 'a mapping')
    if row.get('set') is not None and not (isinstance(row['set'], list)
                                           and all(isinstance(s, str) and '=' in s
                                                   for s in row['set'])):
        bad('set', row['set'], "a list of 'key=value' strings")
    if row.get('cause') is not None:
        check_cause(row['cause'], bool(row.get('lost')), bad)
    if row.get('lost'):
        if row.get('expected') is not None:
            bad('expected', row['expected'], 'null on a lost row (the figure is lost)')
        si = row.get('stand_in')
        if si is not None and not (isinstance(si, dict) and si.get('statement')
                                   and ('max' in si or 'min' in si)):
            bad('stand_in', si, '{statement, max or min}')
        return
    tol = row.get('tolerance')
    if not isinstance(tol, dict) or not tol or set(tol) - TOLERANCE_KEYS:
        bad('tolerance', tol, 'a mapping of abs, rel, min, max')
    if row.get('expected') is None and not ({'min', 'max'} & set(tol)):
        bad('expected', None, 'a value with unit, or bounds (min, max) in the tolerance')
    if row.get('expected') is not None and not ({'abs', 'rel'} & set(tol)):
        bad('tolerance', tol, 'abs or rel with an expected value')
    for key, value in [('expected', row.get('expected'))] + \
            [(f'tolerance.{k}', tol[k]) for k in ('abs', 'min', 'max') if k in tol]:
        if value is not None and not isinstance(value, (int, float)):
            parse_value(value, f'{where}: {key}')
    if 'rel' in tol:
        reader.section('tolerance').number('rel', low=0.0)    # a fraction


class _RowReader(ParamReader):
    """A row's values, named as its errors name them: '<file> row <n>: <key>'."""

    def name(self, key):
        return f'{self.prefix}: {key}'


def check_cause(cause, lost, bad):
    if not isinstance(cause, dict) or cause.get('kind') not in CAUSES:
        bad('cause', cause, 'a mapping with kind: ' + ', '.join(CAUSES))
    kind = cause['kind']
    for key in sorted(set(cause) - CAUSE_KEYS):
        bad(f'cause.{key}', cause[key], 'one of ' + ', '.join(sorted(CAUSE_KEYS)))
    needed = CAUSE_NEEDS[kind] | ({'evidence'} if kind != 'open' else set())
    for key in sorted(needed):
        if not isinstance(cause.get(key), str) or not cause[key].strip():
            bad(f'cause.{key}', cause.get(key), f'a non-empty string for a {kind} cause')
    if 'docs' in cause and not re.fullmatch(r'docs/[\w.-]+\.md#[\w-]+', str(cause['docs'])):
        bad('cause.docs', cause['docs'], 'docs/<page>.md#<anchor>')
    if lost and kind not in ('substitute', 'open'):
        bad('cause.kind', kind, 'substitute or open on a lost row (its figure is lost)')


def parse_value(text, what='value'):
    """'<number> <unit>' -> (number, unit)."""
    m = _VALUE.match(str(text))
    if not m:
        raise ParameterError(what, text, "'<number> <unit>', e.g. '20 ft' or '0.5 1'")
    return float(m.group(1)), m.group(2)


def unit_factor(unit):
    """SI per `unit` for units of vessel_sim/units.py and '1'; None for any other unit string
    (a value in that unit is used as it is)."""
    try:
        return to_si(f'1 {unit}')
    except ValueError:
        return None


def convert(value, unit, target):
    """`value` in `unit` expressed in `target` (the same value when the units are equal)."""
    if value is None or unit == target:
        return value
    a, b = unit_factor(unit), unit_factor(target)
    if a is None or b is None:
        raise ParameterError('unit', f'{unit} -> {target}', 'units of vessel_sim/units.py')
    return value * a / b


def selected(rows, pattern):
    """Rows whose id or scenario matches a glob (a pattern without glob characters matches as a
    substring; None selects every row), and the siblings they are judged against."""
    if not pattern:
        return list(rows)
    glob = pattern if any(c in pattern for c in '*?[') else f'*{pattern}*'
    chosen = {r['id'] for r in rows if fnmatch.fnmatchcase(r['id'], glob)
              or (r.get('scenario') and fnmatch.fnmatchcase(r['scenario'], glob))}
    by_id = {r['id']: r for r in rows}
    for rid in list(chosen):
        at = sibling(by_id[rid])
        while at is not None:
            chosen.add(at)
            at = sibling(by_id[at])
    return [r for r in rows if r['id'] in chosen]


def run_key(scenario, sets):
    return scenario, tuple(sets or ())


def runs_needed(rows):
    """The distinct (scenario, sets) runs of the rows, their combined measures included, in the
    order first needed."""
    out = []
    for r in rows:
        if not r.get('scenario'):
            continue
        keys = [run_key(r['scenario'], r.get('set'))]
        for op in COMBINE:
            other = r['measure'].get(op)
            if other and other.get('scenario'):
                keys.append(run_key(other['scenario'], other.get('set')))
        out += [k for k in keys if k not in out]
    return out


def is_number(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)
