"""A row's measured value (from its runs' summaries or an extractor), its verdict: pass, fail,
lost (listed, never judged) or error (its run crashed or its extractor failed), and for a fail
or lost row its cause (statements.py; `open` when it names none). No ROS."""
import math
import traceback

from . import extractors
from .statements import COMBINE, convert, is_number, parse_value, run_key, unit_factor


class Unmeasured(Exception):
    """A row cannot be measured because a run it needs did not finish."""


def dig(metrics, path, default=None):
    """The value at a dotted path of a summary's metrics (`default` when a part is missing)."""
    value = metrics
    for part in path.split('.'):
        if not isinstance(value, dict) or part not in value:
            return default
        value = value[part]
    return value


def _run_value(runs, scenario, sets, spec, unit):
    run = runs.get(run_key(scenario, sets))
    if run is None or run.status != 'ok':
        raise Unmeasured(f"run {scenario} {' '.join(sets or ())} "
                         f"{'not run' if run is None else run.status}".strip())
    if 'key' in spec:
        return dig(run.metrics, spec['key'], spec.get('default'))
    value = getattr(extractors, spec['extractor'])(run, **(spec.get('args') or {}))
    return _from_si(value, unit)


def _from_si(value, unit):
    """Extractors return SI; a unit vessel_sim/units.py knows is converted from SI, any other is
    the extractor's own."""
    factor = unit_factor(unit)
    return value / factor if is_number(value) and factor else value


def measure(row, runs):
    """The row's measured value in its measure unit (None when the run did not reach it)."""
    m = row['measure']
    unit = m['unit']
    if row.get('scenario'):
        value = _run_value(runs, row['scenario'], row.get('set'), m, unit)
    else:
        value = _from_si(getattr(extractors, m['extractor'])(**(m.get('args') or {})), unit)
    for op in COMBINE:
        other = m.get(op)
        if other is None:
            continue
        scenario = other.get('scenario', row.get('scenario'))
        sets = other.get('set', None if 'scenario' in other else row.get('set'))
        b = _run_value(runs, scenario, sets, dict(other, unit=unit), unit)
        if not (is_number(value) and is_number(b)):
            return None
        value = value - b if op == 'minus' else value + b if op == 'plus' else \
            (value / b if b else math.nan)
    return float(value) if is_number(value) else None


def display_unit(row):
    """The unit the row is judged and shown in: the expected value's, else its bounds', else
    the measure's."""
    tol = row.get('tolerance') or {}
    for text in (row.get('expected'), tol.get('min'), tol.get('max')):
        if isinstance(text, str):
            return parse_value(text)[1]
    return row['measure']['unit']


def _in_unit(text, unit):
    if isinstance(text, (int, float)):
        return float(text)
    value, u = parse_value(text)
    return convert(value, u, unit)


def judge(row, measured, unit):
    """(passed, allowed text) of a measured value against the row's expected value and
    tolerance, all in `unit`."""
    tol = row['tolerance']
    ok, parts = True, []
    expected = _in_unit(row['expected'], unit) if row.get('expected') is not None else None
    if expected is not None:
        allowed = 0.0
        if 'abs' in tol:
            allowed = max(allowed, _in_unit(tol['abs'], unit))
            parts.append(f'+-{_in_unit(tol["abs"], unit):g} {unit}')
        if 'rel' in tol:
            allowed = max(allowed, float(tol['rel']) * abs(expected))
            parts.append(f'+-{100.0 * float(tol["rel"]):g} %')
        ok = measured is not None and abs(measured - expected) <= allowed * (1 + 1e-12) + 1e-12
    for key, sign in (('min', 1.0), ('max', -1.0)):
        if key in tol:
            bound = _in_unit(tol[key], unit)
            parts.append(f'{">=" if sign > 0 else "<="} {bound:g} {unit}')
            ok = ok and measured is not None and sign * (measured - bound) >= 0.0
    return bool(ok), ', '.join(parts)


UNEXPLAINED = {'kind': 'open', 'evidence': 'the row names no cause'}


def evaluate(row, runs):
    """The row's result: everything of the row plus measured, unit, status, allowed, error,
    cause and the stand-in's verdict for a lost row."""
    out = _evaluate(row, runs)
    out['cause'] = (dict(row.get('cause') or UNEXPLAINED)
                    if out['status'] in ('fail', 'lost') else None)
    return out


def settle(results):
    """A source-inconsistent row stands on its sibling: when the sibling neither passes nor has a
    cause that stands (or was not measured), the row's cause is open. Returns `results`."""
    by_id = {r['id']: r for r in results}

    def stands(rid):
        r = by_id.get(rid)
        if r is None or r['status'] in ('pass', 'error'):
            return r is not None and r['status'] == 'pass'
        cause = r['cause']
        return cause['kind'] != 'open' and (cause['kind'] != 'source-inconsistent'
                                            or stands(cause['sibling']))
    for r in results:
        cause = r['cause']
        if cause and cause['kind'] == 'source-inconsistent' and not stands(cause['sibling']):
            r['cause'] = dict(cause, kind='open', evidence=(
                f"its sibling {cause['sibling']} neither passes nor has a cause that stands; "
                f"{cause['evidence']}"))
    return results


def _evaluate(row, runs):
    out = {k: row.get(k) for k in ('id', 'vessel', 'statement', 'source', 'scenario', 'set',
                                   'measure', 'expected', 'tolerance', 'reason')}
    out['lost'] = bool(row.get('lost'))
    unit = display_unit(row)
    out.update(unit=unit, measured=None, error=None, allowed='')
    try:
        value = measure(row, runs)
        out['measured'] = convert(value, row['measure']['unit'], unit)
    except Unmeasured as e:
        out.update(status='error', error=str(e))
        return out
    except Exception as e:              # an extractor's fault: reported, the others go on
        out.update(status='error', error=f'{type(e).__name__}: {e}',
                   traceback=traceback.format_exc(limit=4))
        return out
    if out['lost']:
        out['status'] = 'lost'
        si = row.get('stand_in')
        if si:
            bound = float(si['max'] if 'max' in si else si['min'])
            passed = out['measured'] is not None and (
                out['measured'] <= bound if 'max' in si else out['measured'] >= bound)
            out['stand_in'] = dict(si, status='pass' if passed else 'fail')
        return out
    passed, out['allowed'] = judge(row, out['measured'], unit)
    out['status'] = 'pass' if passed else 'fail'
    return out
