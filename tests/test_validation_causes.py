"""The causes of the validation's fail and lost rows, without runs: a cause's keys are checked
with a one-line error, siblings exist and end, `--only` brings them along, a fail row without a
cause is open, a source-inconsistent row stands on its sibling, the counts by verdict and cause
and the exit code. Plus the statement files themselves: no open cause, and every lost row names
its substitute."""
import pytest

from vessel_sim.parameters import ParameterError
from vessel_sim.validation import extractors
from vessel_sim.validation.cli import exit_code
from vessel_sim.validation.judge import evaluate, settle
from vessel_sim.validation.report import count_cells, count_columns, counts
from vessel_sim.validation.statements import check_row, check_siblings, load_rows, selected


def row(rid, expected='1 m', cause=None, **more):
    out = {'id': rid, 'statement': 's', 'reason': 'r',
           'source': {'docs': 'docs/ship.md#rudder', 'section': 'b'},
           'measure': {'extractor': 'fixed_value', 'unit': 'm'}, 'expected': expected,
           'tolerance': {'abs': '0.1 m'}, **more}
    if cause:
        out['cause'] = cause
    return out


def inconsistent(sibling):
    return {'kind': 'source-inconsistent', 'evidence': 'its own equations give 2 m',
            'sibling': sibling}


@pytest.fixture
def measured(monkeypatch):
    """Every row measures 2 m (an extractor of no run)."""
    monkeypatch.setattr(extractors, 'fixed_value', lambda: 2.0, raising=False)


@pytest.mark.parametrize('cause, key', [
    ({'kind': 'wrong', 'evidence': 'e'}, 'cause'),
    ({'kind': 'source-inconsistent', 'evidence': 'e'}, 'cause.sibling'),
    ({'kind': 'substitute', 'evidence': 'e', 'docs': 'docs/ship.md#rudder'}, 'cause.substitute'),
    ({'kind': 'model-departure', 'evidence': 'e'}, 'cause.docs'),
    ({'kind': 'model-departure', 'evidence': 'e', 'docs': 'ship.md'}, 'cause.docs'),
    ({'kind': 'model-departure', 'docs': 'docs/ship.md#rudder'}, 'cause.evidence'),
    ({'kind': 'open', 'why': 'x'}, 'cause.why'),
])
def test_a_bad_cause_is_named(cause, key):
    with pytest.raises(ParameterError, match=key.replace('.', r'\.')):
        check_row(row('x.y', cause=cause), 'ship.yaml row 1')
    check_row(row('x.y', cause={'kind': 'open'}), 'ship.yaml row 1')     # open needs nothing


def test_a_lost_row_is_substitute_or_open():
    lost = row('x.y', expected=None, lost=True,
               cause={'kind': 'model-departure', 'evidence': 'e', 'docs': 'docs/ship.md#rudder'})
    with pytest.raises(ParameterError, match='cause.kind'):
        check_row(lost, 'ship.yaml row 1')
    check_row(dict(lost, cause={'kind': 'substitute', 'evidence': 'the figure is lost',
                                'substitute': 'IMO', 'docs': 'docs/ship.md#rudder'}), 'row 1')


def test_siblings_exist_and_end():
    with pytest.raises(ParameterError, match='the id of another row'):
        check_siblings([row('a', cause=inconsistent('nowhere'))])
    with pytest.raises(ParameterError, match='a -> b -> a'):
        check_siblings([row('a', cause=inconsistent('b')), row('b', cause=inconsistent('a'))])
    check_siblings([row('a', cause=inconsistent('b')), row('b', cause=inconsistent('c')),
                    row('c')])


def test_only_brings_the_siblings_along():
    rows = [row('v.a', cause=inconsistent('w.b')), row('w.b', cause=inconsistent('w.c')),
            row('w.c'), row('w.d')]
    assert [r['id'] for r in selected(rows, 'v.*')] == ['v.a', 'w.b', 'w.c']
    assert [r['id'] for r in selected(rows, 'w.d')] == ['w.d']


def test_a_fail_without_a_cause_is_open_and_a_pass_has_none(measured):
    failed = evaluate(row('a'), {})
    assert failed['status'] == 'fail' and failed['cause']['kind'] == 'open'
    passed = evaluate(row('b', expected='2 m', cause=inconsistent('a')), {})
    assert passed['status'] == 'pass' and passed['cause'] is None
    lost = evaluate(row('c', expected=None, lost=True), {})
    assert lost['status'] == 'lost' and lost['cause']['kind'] == 'open'


def test_a_source_inconsistent_row_stands_on_its_sibling(measured):
    departure = {'kind': 'model-departure', 'evidence': 'e', 'docs': 'docs/ship.md#rudder'}
    results = settle([evaluate(r, {}) for r in [
        row('a', cause=inconsistent('a_tf')), row('a_tf', expected='2 m'),      # sibling passes
        row('b', cause=inconsistent('b_tf')), row('b_tf'),                      # sibling open
        row('c', cause=inconsistent('c_tf')), row('c_tf', cause=inconsistent('c_eq')),
        row('c_eq', cause=departure),                                           # chain stands
        row('d', cause=inconsistent('d_tf'))]])                                 # not measured
    kinds = {r['id']: r['cause'] and r['cause']['kind'] for r in results}
    assert kinds == {'a': 'source-inconsistent', 'a_tf': None, 'b': 'open', 'b_tf': 'open',
                     'c': 'source-inconsistent', 'c_tf': 'source-inconsistent',
                     'c_eq': 'model-departure', 'd': 'open'}
    assert 'b_tf neither passes' in next(r for r in results if r['id'] == 'b')['cause'][
        'evidence']
    c = counts(results)
    assert (c['pass'], c['fail'], c['open']) == (1, 7, 3)
    assert c['causes']['fail'] == {'source-inconsistent': 3, 'substitute': 0,
                                   'model-departure': 1, 'open': 3}
    cells = dict(zip(count_columns(), count_cells(c)))
    assert cells[('pass', None)] == 1 and cells[('fail', 'open')] == 3
    assert sum(count_cells(c)) == len(results)


def test_exit_code_is_1_on_an_open_row_a_crash_or_strict_failures():
    clean = {'error': 0, 'open': 0, 'fail': 4}
    assert exit_code(clean, False, False) == 0
    assert exit_code(dict(clean, open=1), False, False) == 1
    assert exit_code(dict(clean, error=1), False, False) == 1
    assert exit_code(clean, True, False) == 1
    assert exit_code(clean, False, True) == 1
    assert exit_code(dict(clean, fail=0), False, True) == 0



def test_the_statement_files_name_no_open_cause_and_every_lost_row_its_substitute():
    for r in load_rows():                   # (load_rows checks the siblings)
        cause = r.get('cause') or {}
        assert cause.get('kind') != 'open', f"{r['id']}: an open cause in the files"
        if r.get('lost'):
            assert cause.get('kind') == 'substitute', f"{r['id']}: a lost row names no cause"
