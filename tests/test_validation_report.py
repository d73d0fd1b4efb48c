"""scripts/validate on a small selection (library runs): the structure of validation.json, each
verdict consistent with its expected value, tolerance and measurement, every fail row's cause
with its sibling judged too, the counts by verdict and cause at the report's head, the
exit-code rules (1 on an open row), and a report.html whose plots exist. Plus the statement
files' own checks (no run)."""
import json
import math
import os
import re
import subprocess

import pytest
import yaml

from vessel_sim.parameters import ParameterError
from vessel_sim.validation.statements import (check_row, convert, load_rows, parse_value, selected,
                                              vessels as statement_vessels)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIELDS = {'id', 'vessel', 'statement', 'source', 'scenario', 'set', 'measure', 'expected',
          'tolerance', 'reason', 'lost', 'unit', 'measured', 'status', 'allowed', 'error',
          'cause'}
# one short library run (hydrofoil S1, 10 s simulated): the thesis's statements, which fail
# (source-inconsistent), and their siblings, the figures of the thesis's own equations
ONLY = 'hydrofoil.s1.*'


def validate(out, *args):
    return subprocess.run([os.path.join(ROOT, 'scripts', 'validate'), '--library', '--out',
                           str(out), *args], capture_output=True, text=True, timeout=300)


@pytest.fixture(scope='module')
def small_run(tmp_path_factory):
    out = tmp_path_factory.mktemp('validation')
    proc = validate(out, '--only', ONLY)
    with open(out / 'validation.json') as f:
        return out, proc, json.load(f)


def _value(text, unit):
    value, u = parse_value(text)
    return convert(value, u, unit)


def test_every_row_has_its_fields_and_a_consistent_verdict(small_run):
    _, _, doc = small_run
    assert doc['rows'] and all(r['id'].startswith('hydrofoil.s1.') for r in doc['rows'])
    for r in doc['rows']:
        assert FIELDS <= set(r), r['id']
        assert r['source']['docs'].startswith('docs/') and r['source']['section']
        assert r['status'] in ('pass', 'fail', 'lost', 'error')
        if r['status'] in ('pass', 'fail'):
            expected = _value(r['expected'], r['unit'])
            tol = r['tolerance']
            allowed = max(_value(tol['abs'], r['unit']) if 'abs' in tol else 0.0,
                          tol.get('rel', 0.0) * abs(expected))
            inside = abs(r['measured'] - expected) <= allowed + 1e-12
            assert (r['status'] == 'pass') == inside, r['id']
    assert doc['counts']['total'] == len(doc['rows'])
    assert sum(doc['counts'][s] for s in ('pass', 'fail', 'lost', 'error')) == len(doc['rows'])


def test_every_fail_names_its_cause_and_its_sibling_is_judged(small_run):
    _, _, doc = small_run
    by_id = {r['id']: r for r in doc['rows']}
    failed = [r for r in doc['rows'] if r['status'] == 'fail']
    assert {r['id'] for r in failed} >= {'hydrofoil.s1.rise_time', 'hydrofoil.s1.overshoot'}
    for r in doc['rows']:
        assert (r['cause'] is None) == (r['status'] == 'pass'), r['id']
    for r in failed:
        cause = r['cause']
        assert cause['kind'] == 'source-inconsistent' and cause['evidence'], r['id']
        sibling = by_id[cause['sibling']]               # selected along with the row
        assert sibling['status'] == 'pass' and sibling['measured'] == r['measured']
    c = doc['counts']
    assert c['open'] == 0 and c['causes']['fail']['source-inconsistent'] == len(failed)


def test_the_head_counts_the_rows_by_verdict_and_cause(small_run):
    out, _, doc = small_run
    c = doc['vessels']['hydrofoil']
    cells = [str(c['total']), str(c['pass']), str(c['causes']['fail']['source-inconsistent'])]
    md = (out / 'report.md').read_text()
    head = md[:md.index('## Hydrofoil')]
    row = next(line for line in head.splitlines() if line.startswith('| Hydrofoil |'))
    assert row.split(' | ')[1:4] == cells
    assert '| vessel | rows | pass | fail: source-inconsistent |' in head
    page = (out / 'report.html').read_text()
    head = page[:page.index('<h2')]
    assert '<th>fail: source-inconsistent</th>' in head and \
        f'<td>Hydrofoil</td><td>{c["total"]}</td><td>{c["pass"]}</td><td>{cells[2]}</td>' in head
    sibling = doc['rows'][0]['cause'] and doc['rows'][0]['cause']['sibling']
    assert sibling and f'href="#row-{sibling}"' in page and f'id="row-{sibling}"' in page


def test_report_states_version_and_wall_time_and_its_plots_exist(small_run):
    out, _, doc = small_run
    version = subprocess.run(['git', '-C', ROOT, 'describe', '--always', '--dirty'],
                             capture_output=True, text=True).stdout.strip()
    assert doc['version'] == version and doc['wall_time_s'] > 0.0
    page = (out / 'report.html').read_text()
    assert version in page and 'wall time' in page
    images = re.findall(r'<img src="([^"]+)"', page)
    assert any('deviation' in p for p in images) and any('runs/' in p for p in images)
    for p in images:
        assert not os.path.isabs(p) and (out / p).is_file(), p
    links = re.findall(r'<a href="([^"#]+)#', page)
    assert links and all((out / link).is_file() for link in links)     # the docs pages
    assert 'hydrofoil.s1.rise_time' in (out / 'report.md').read_text()


def test_exit_code_follows_the_rules(small_run, tmp_path):
    _, proc, doc = small_run
    assert proc.returncode == 0, proc.stderr       # every row ran (failures are not crashes)
    if any(r['status'] == 'fail' for r in doc['rows']):
        strict = validate(tmp_path / 'strict', '--only', ONLY, '--strict')
        assert strict.returncode == 1
    bad = validate(tmp_path / 'none', '--only', 'no-such-row')
    assert bad.returncode == 2 and 'no row matches' in bad.stderr


def statements(tmp_path, rows):
    """A statement directory holding `rows` (each with its vessel) and nothing else."""
    data = tmp_path / 'statements'
    data.mkdir(parents=True)
    for vessel in statement_vessels():
        chosen = [{k: v for k, v in r.items() if k != 'vessel'} for r in rows
                  if r['vessel'] == vessel]
        (data / f'{vessel}.yaml').write_text(yaml.safe_dump({'rows': chosen}))
    return dict(os.environ, VESSEL_VALIDATION_DATA=str(data))


def test_an_open_row_gives_exit_1_and_is_counted(tmp_path):
    """C7 (a model row, no run) fails; without its cause it is open, with it and its sibling
    the validation passes."""
    rows = {r['id']: r for r in load_rows()}
    c7, sibling = rows['hydrofoil.linear.C7'], rows['hydrofoil.linear.C7_listing']
    runs = {}
    for name, chosen in (('explained', [c7, sibling]),
                         ('open', [{k: v for k, v in c7.items() if k != 'cause'}])):
        proc = subprocess.run([os.path.join(ROOT, 'scripts', 'validate'), '--library', '--out',
                               str(tmp_path / name / 'out')], capture_output=True, text=True,
                              timeout=300, env=statements(tmp_path / name, chosen))
        doc = json.loads((tmp_path / name / 'out' / 'validation.json').read_text())
        runs[name] = proc, doc
    proc, doc = runs['explained']
    assert proc.returncode == 0, proc.stderr
    assert doc['counts']['open'] == 0 and doc['counts']['causes']['fail'][
        'source-inconsistent'] == 1
    proc, doc = runs['open']
    assert proc.returncode == 1 and 'open: hydrofoil.linear.C7' in proc.stderr
    assert doc['rows'][0]['cause']['kind'] == 'open'
    assert doc['counts']['open'] == 1 and doc['counts']['causes']['fail']['open'] == 1
    md = (tmp_path / 'open' / 'out' / 'report.md').read_text()
    assert '| Hydrofoil | 1 | 0 | 0 | 0 | 0 | 1 |' in md and '1 open' in md


def test_a_crashed_run_gives_exit_1_and_error_rows(tmp_path):
    scenario = yaml.safe_load(open(os.path.join(ROOT, 'ros_ws', 'src', 'vessel_sim', 'scenarios',
                                                'hydrofoil_s1_height_step_up.yaml')))
    scenario['duration'] = 1.0
    scenario['nodes'][0]['executable'] = 'no_such_law'    # the run fails at start-up
    path = tmp_path / 'broken.yaml'
    path.write_text(yaml.safe_dump(scenario))
    rows = [{k: v for k, v in dict(r, scenario=str(path)).items() if k != 'cause'}
            for r in load_rows() if r['id'] == 'hydrofoil.s1.rise_time']
    env = statements(tmp_path, rows)
    proc = subprocess.run([os.path.join(ROOT, 'scripts', 'validate'), '--library', '--out',
                           str(tmp_path / 'out')], capture_output=True, text=True, timeout=300,
                          env=env)
    assert proc.returncode == 1
    doc = json.loads((tmp_path / 'out' / 'validation.json').read_text())
    assert [r['status'] for r in doc['rows']] == ['error']
    assert doc['runs'][0]['status'] == 'failed'


def test_statement_files_load_and_every_lost_row_has_no_expected_value():
    rows = load_rows()
    assert {r['vessel'] for r in rows} == set(statement_vessels()) and len(rows) > 100
    for r in rows:
        assert (r.get('expected') is None) or not r.get('lost')
    coefficients = [r['id'] for r in selected(rows, 'hydrofoil.linear.C[0-9]')]
    assert len(coefficients) == 10 and 'hydrofoil.linear.C7_listing' in coefficients  # C7's sibling
    assert selected(rows, 'ship_spiral_25_8kn') and \
        all('8kn' in r['id'] for r in selected(rows, 'ship_spiral_25_8kn'))


def test_a_bad_row_is_named():
    row = {'id': 'x.y', 'statement': 's', 'reason': 'r',
           'source': {'docs': 'docs/ship.md#rudder', 'section': 'b'},
           'measure': {'key': 'k', 'unit': 'm'}, 'expected': '3 m', 'tolerance': {'rel': -1}}
    with pytest.raises(ParameterError, match='tolerance.rel'):
        check_row(row, 'ship.yaml row 1')
    with pytest.raises(ParameterError, match='expected'):
        check_row(dict(row, expected='three metres', tolerance={'rel': 0.1}), 'ship.yaml row 1')
    assert math.isclose(convert(1.0, 'ft', 'm'), 0.3048)
