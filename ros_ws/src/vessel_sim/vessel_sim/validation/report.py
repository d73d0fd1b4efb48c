"""The validation's outputs: validation.json (every row's result), report.md and report.html (at
the head the rows counted by verdict and cause per vessel; a table per vessel, each fail or lost
row with its cause and evidence; the wall time, the project version, plots: each vessel's
measured against expected in tolerance units, and the time histories the runs drew from their
bags). The HTML is standalone: inline style, images by relative path, no script."""
import html
import json
import math
import os
import shutil

from .. import registry
from .statements import CAUSES, is_number

STATUSES = ('pass', 'fail', 'lost', 'error')
# the causes a verdict can have (a lost row's figure is lost: substitute, or not yet explained)
VERDICT_CAUSES = {'fail': CAUSES, 'lost': ('substitute', 'open')}


def counts(results):
    """Rows by verdict, the fail and lost rows by cause, and how many are open."""
    out = {s: 0 for s in STATUSES}
    causes = {v: {c: 0 for c in kinds} for v, kinds in VERDICT_CAUSES.items()}
    for r in results:
        out[r['status']] += 1
        if r['status'] in causes:
            causes[r['status']][r['cause']['kind']] += 1
    out.update(total=len(results), causes=causes,
               open=sum(c['open'] for c in causes.values()))
    return out


def count_columns():
    """(verdict, cause or None) of the head's count table, after the vessel and its rows."""
    return [('pass', None)] + [(v, c) for v, kinds in VERDICT_CAUSES.items() for c in kinds] + \
        [('error', None)]


def count_cells(c):
    return [c[v] if cause is None else c['causes'][v][cause] for v, cause in count_columns()]


def verdict_line(c):
    return (f"{c['total']} rows: {c['pass']} pass, {c['fail']} fail, {c['lost']} lost, "
            f"{c['error']} error; {c['open']} open")


def deviation(r):
    """(measured - expected) in units of the allowed deviation, or None when not defined."""
    tol, unit = r.get('tolerance') or {}, r['unit']
    if r['status'] not in ('pass', 'fail') or r.get('expected') is None or \
            not is_number(r['measured']):
        return None
    from .judge import _in_unit
    expected = _in_unit(r['expected'], unit)
    allowed = max(_in_unit(tol['abs'], unit) if 'abs' in tol else 0.0,
                  float(tol.get('rel', 0.0)) * abs(expected))
    if allowed <= 0.0:
        return 0.0 if r['measured'] == expected else \
            math.copysign(math.inf, r['measured'] - expected)
    return (r['measured'] - expected) / allowed


def deviation_plot(results, vessel, path):
    """Horizontal bars: each judged row's deviation in tolerance units (inside +-1 passes)."""
    from ..plots.figure import subplots
    rows = [(r['id'], deviation(r)) for r in results if deviation(r) is not None]
    if not rows:
        return None
    fig, ax = subplots(figsize=(8.0, 0.6 + 0.22 * len(rows)))
    labels = [i.split('.', 1)[1] for i, _ in rows]
    values = [max(-5.0, min(5.0, d)) for _, d in rows]
    colours = ['tab:green' if abs(d) <= 1.0 else 'tab:red' for _, d in rows]
    ax.barh(range(len(rows)), values, color=colours)
    ax.plot(values, range(len(rows)), 'k|', ms=8)        # a mark also where the bar is empty
    ax.axvspan(-1.0, 1.0, color='0.9', zorder=0)
    ax.set_yticks(range(len(rows)), labels, fontsize=7)
    ax.invert_yaxis()
    ax.set_xlim(-5.2, 5.2)
    ax.set_xlabel('(measured - expected) / tolerance   (clipped at +-5; inside +-1 passes)')
    ax.set_title(f'{_title(vessel)}: measured against expected')
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    return path


def _fmt(v):
    if v is None:
        return '-'
    if isinstance(v, float):
        return f'{v:.4g}'
    return str(v)


def cause_text(cause, docs_root, fmt):
    """A row's cause as text: its kind, evidence, substitute, docs link and sibling, in the
    format `fmt` (MARKDOWN or HTML: escape, emphasis, link(href, text), sibling(id))."""
    escape, emphasis, link, sibling = fmt
    evidence = (cause.get('evidence') or 'not yet explained').strip().rstrip('.')
    text = f"{emphasis(escape(cause['kind']))}: {escape(evidence)}."
    if cause.get('substitute'):
        text += f" Substitute: {escape(cause['substitute'])}."
    if cause.get('docs'):
        text += ' ' + link(f"{docs_root}/{cause['docs']}", cause['docs'])
    if cause.get('sibling'):
        text += f" Sibling: {sibling(cause['sibling'])}."
    return text


def row_cells(r):
    """(statement, source, expected, tolerance and reason, measured, result) as plain text."""
    src = r['source']
    expected = r['expected'] if r.get('expected') is not None else (
        'lost' if r['lost'] else '-')
    tol = r['allowed'] or ('-' if not r['lost'] else '')
    if r['lost'] and r.get('stand_in'):
        tol = f"stand-in: {r['stand_in']['statement']} ({r['stand_in']['status']})"
    measured = '-' if r['measured'] is None else f"{_fmt(r['measured'])} {r['unit']}"
    result = r['status'] + (f" ({r['error']})" if r.get('error') else '')
    return (r['statement'], src['docs'], src['section'], str(expected), tol, r['reason'],
            measured, result)


def _md_escape(text):
    return str(text).replace('|', '\\|').replace('\n', ' ')


MARKDOWN = (_md_escape, lambda t: t, lambda href, t: f'[{_md_escape(t)}]({href})',
            lambda rid: f'`{rid}`')
HTML = (html.escape, lambda t: f'<b>{t}</b>',
        lambda href, t: f'<a href="{html.escape(href)}">{html.escape(t)}</a>',
        lambda rid: f'<a href="#row-{html.escape(rid)}"><code>{html.escape(rid)}</code></a>')


INTRO = ('Expected values and tolerances come from `ros_ws/src/vessel_sim/validation/`, fixed '
         'before the first measurement. A lost row is listed with the measured value for '
         'reference, never judged; its stand-in, where one exists, is judged separately. Every '
         'fail or lost row names its cause: source-inconsistent (the source contradicts itself; '
         'its sibling row computes the figure from the source\'s own equations and is judged on '
         'it), substitute (the source\'s data are lost; what stands in), model-departure (a '
         'documented limit of the model) or open (not yet explained).')


def count_header():
    return ['vessel', 'rows'] + [v if c is None else f'{v}: {c}' for v, c in count_columns()]


def _title(vessel):
    return registry.vessel(vessel).title


def count_rows(doc):
    """[(label, counts)] of the vessels with rows, then all."""
    return [(_title(v), c) for v, c in doc['vessels'].items() if c['total']] + \
        [('all', doc['counts'])]


def write_markdown(doc, path):
    lines = ['# Validation report', '',
             f"Project version `{doc['version']}`, {doc['mode']} runs, wall time "
             f"{doc['wall_time_s']:.0f} s ({len(doc['runs'])} runs, "
             f"{verdict_line(doc['counts'])})."
             + (f" Rows selected by `--only {doc['only']}`." if doc['only'] else ''), '',
             '| ' + ' | '.join(count_header()) + ' |', '|---' * len(count_header()) + '|']
    for label, c in count_rows(doc):
        lines.append(f'| {label} | {c["total"]} | ' + ' | '.join(map(str, count_cells(c))) + ' |')
    lines += ['', INTRO, '']
    for vessel in doc['vessels']:
        rows = [r for r in doc['rows'] if r['vessel'] == vessel]
        if not rows:
            continue
        lines += [f'## {_title(vessel)}', '', verdict_line(doc['vessels'][vessel]) + '.', '']
        plot = doc['plots'].get(vessel)
        if plot:
            lines += [f'![{vessel}: measured against expected]({plot})', '']
        lines += ['| id | statement | source | expected | tolerance (reason) | measured | result |',
                  '|---|---|---|---|---|---|---|']
        for r in rows:
            st, docs, section, exp, tol, reason, meas, res = map(_md_escape, row_cells(r))
            link = f"[{docs}]({doc['docs_root']}/{docs})"
            cause = f"; {cause_text(r['cause'], doc['docs_root'], MARKDOWN)}" \
                if r.get('cause') else ''
            lines.append(f"| `{r['id']}` | {st} | {link} ({section}) | {exp} | "
                         f"{tol}; {reason} | {meas} | **{res}**{cause} |")
        lines.append('')
    bad = [run for run in doc['runs'] if run['status'] != 'ok']
    if bad:
        lines += ['## Runs that did not finish', '']
        for run in bad:
            tail = (run.get('log_tail') or '').strip().splitlines()[-1:] or ['']
            lines.append(f"- {run['scenario']} {' '.join(run['set'])}: {run['status']}: "
                         f"{_md_escape(tail[0][:300])}")
        lines.append('')
    with open(path, 'w') as f:
        f.write('\n'.join(lines))


STYLE = """body{font-family:sans-serif;margin:1.5em;max-width:110em}
table{border-collapse:collapse;font-size:0.85em;margin-bottom:1.5em}
td,th{border:1px solid #bbb;padding:0.25em 0.4em;vertical-align:top}th{background:#eee}
td.pass{background:#d9f2d9}td.fail{background:#f8d0d0}td.lost{background:#e8e8e8}
td.error{background:#ffe0a0}code{font-size:0.95em}img{max-width:100%;margin:0.3em 0}
details{margin:0.4em 0}.reason{color:#555}"""


def _html_counts(doc):
    head = ''.join(f'<th>{html.escape(h)}</th>' for h in count_header())
    body = ''.join(f'<tr><td>{html.escape(label)}</td><td>{c["total"]}</td>'
                   + ''.join(f'<td>{n}</td>' for n in count_cells(c)) + '</tr>'
                   for label, c in count_rows(doc))
    return f'<table class="counts"><tr>{head}</tr>{body}</table>'


def write_html(doc, path):
    e = html.escape
    out = ['<!DOCTYPE html><html><head><meta charset="utf-8"><title>Validation report</title>',
           f'<style>{STYLE}</style></head><body><h1>Validation report</h1>',
           f"<p>Project version <code>{e(doc['version'])}</code>, {e(doc['mode'])} runs, wall "
           f"time {doc['wall_time_s']:.0f} s ({len(doc['runs'])} runs, "
           f"{verdict_line(doc['counts'])})."
           + (f" Rows selected by <code>--only {e(doc['only'])}</code>." if doc['only'] else '')
           + '</p>', _html_counts(doc),
           '<p>' + e(INTRO).replace('`ros_ws/src/vessel_sim/validation/`',
                                    '<code>ros_ws/src/vessel_sim/validation/</code>') + '</p>']
    for vessel in doc['vessels']:
        rows = [r for r in doc['rows'] if r['vessel'] == vessel]
        if not rows:
            continue
        out.append(f"<h2 id=\"{vessel}\">{e(_title(vessel))}</h2>"
                   f"<p>{e(verdict_line(doc['vessels'][vessel]))}.</p>")
        if doc['plots'].get(vessel):
            out.append(f"<img src=\"{e(doc['plots'][vessel])}\" alt=\"{vessel}: measured "
                       'against expected">')
        out.append('<table><tr><th>id</th><th>statement</th><th>source</th><th>expected</th>'
                   '<th>tolerance and reason</th><th>measured</th><th>result</th></tr>')
        for r in rows:
            st, docs, section, exp, tol, reason, meas, res = row_cells(r)
            cause = '<br>' + cause_text(r['cause'], doc['docs_root'], HTML) \
                if r.get('cause') else ''
            out.append(f"<tr id=\"row-{e(r['id'])}\"><td><code>{e(r['id'])}</code></td>"
                       f"<td>{e(st)}</td>"
                       f"<td><a href=\"{e(doc['docs_root'] + '/' + docs)}\">{e(docs)}</a><br>"
                       f"{e(section)}</td>"
                       f"<td>{e(exp)}</td><td>{e(tol)}<br><span class=\"reason\">{e(reason)}"
                       f"</span></td><td>{e(meas)}</td><td class=\"{r['status']}\">{e(res)}"
                       f'{cause}</td></tr>')
        out.append('</table>')
        histories = [h for h in doc['histories'] if h['vessel'] == vessel]
        if histories:
            out.append('<h3>Time histories (from the runs\' bags)</h3>')
        for h in histories:
            label = h['scenario'] + (' ' + ' '.join(h['set']) if h['set'] else '')
            imgs = ''.join(f'<img src="{e(p)}" alt="{e(label)}">' for p in h['plots'])
            out.append(f'<details><summary>{e(label)}</summary>{imgs}</details>')
    out.append('</body></html>')
    with open(path, 'w') as f:
        f.write('\n'.join(out))


def copy_histories(runs, vessel_of, out_dir):
    """Copy each run's plots under plots/runs/<case>/; [{vessel, scenario, set, plots}]."""
    out = []
    for run in runs.values():
        if run.status != 'ok':
            continue
        case = os.path.basename(os.path.dirname(os.path.dirname(run.run_dir)))
        target = os.path.join(out_dir, 'plots', 'runs', case)
        os.makedirs(target, exist_ok=True)
        plots = []
        for p in run.plots():
            if os.path.isfile(p):
                shutil.copy(p, target)
                plots.append(os.path.relpath(os.path.join(target, os.path.basename(p)), out_dir))
        out.append({'vessel': vessel_of.get(run.scenario, 'ship'), 'scenario': run.scenario,
                    'set': list(run.sets), 'plots': plots})
    return sorted(out, key=lambda h: (h['scenario'], h['set']))


def write(doc, out_dir):
    """validation.json, report.md, report.html (the plots already in doc)."""
    with open(os.path.join(out_dir, 'validation.json'), 'w') as f:
        json.dump(doc, f, indent=1, allow_nan=False, default=str)
    write_markdown(doc, os.path.join(out_dir, 'report.md'))
    write_html(doc, os.path.join(out_dir, 'report.html'))
