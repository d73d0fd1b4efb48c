"""A campaign's results: results.csv and results.parquet (one row per case), summary.md (per
measure: mean, std, percentiles, and the case with the largest value, with its seed and
parameters), and plots (a histogram per measure, each measure against each parameter)."""
import math
import os

import numpy as np

FIXED = ['case', 'seed', 'status', 'wall_s', 'commit', 'host']
NOT_MEASURES = set(FIXED) | {'log_tail', 'run_dir', 'scenario_hash'}


def table(rows, parameters):
    """The rows as a pandas DataFrame, columns: case, seed, status, wall_s, commit, host, the
    parameters, the measures (sorted), log_tail and run_dir where present."""
    import pandas as pd
    df = pd.DataFrame(rows)
    for col in FIXED + list(parameters):
        if col not in df:
            df[col] = None
    measures = sorted(c for c in df.columns if c not in NOT_MEASURES and c not in parameters)
    tail = [c for c in ('log_tail', 'run_dir') if c in df]
    return df[FIXED + list(parameters) + measures + tail].sort_values('case'), measures


def write(rows, parameters, out_dir, title):
    """Write results.csv, results.parquet, summary.md and plots/; returns the DataFrame."""
    df, measures = table(rows, parameters)
    df.to_csv(os.path.join(out_dir, 'results.csv'), index=False)
    # parquet needs one type per column: a measure mixing numbers and nulls stays float
    df.astype({m: 'float64' for m in measures if _numeric(df[m])}).to_parquet(
        os.path.join(out_dir, 'results.parquet'), index=False)
    with open(os.path.join(out_dir, 'summary.md'), 'w') as f:
        f.write(summary_md(df, measures, parameters, title))
    plots(df, measures, parameters, os.path.join(out_dir, 'plots'))
    return df


def _numeric(col):
    return all(v is None or (isinstance(v, (int, float)) and not isinstance(v, bool))
               or (isinstance(v, float) and math.isnan(v)) for v in col)


def summary_md(df, measures, parameters, title):
    counts = df['status'].value_counts().to_dict()
    lines = [f'# {title}', '',
             f"{len(df)} cases: {counts.get('ok', 0)} ok, {counts.get('failed', 0)} failed, "
             f"{counts.get('timeout', 0)} timed out; "
             f"commit {', '.join(sorted(set(map(str, df['commit']))))}.",
             '', '| measure | n | mean | std | p5 | p50 | p95 | largest (case, seed, parameters) |',
             '|---|---|---|---|---|---|---|---|']
    ok = df[df['status'] == 'ok']
    for m in measures:
        values = ok[m].astype(float, errors='ignore') if _numeric(ok[m]) else None
        if values is None:
            continue
        v = values.dropna()
        if v.empty:
            lines.append(f'| {m} | 0 | | | | | | |')
            continue
        worst = ok.loc[v.idxmax()]
        where = ', '.join(f'{p} = {worst[p]}' for p in parameters)
        p5, p50, p95 = np.percentile(v, [5, 50, 95])
        lines.append(f'| {m} | {len(v)} | {v.mean():.4g} | {v.std(ddof=0):.4g} | {p5:.4g} | '
                     f'{p50:.4g} | {p95:.4g} | {v.max():.4g} ({worst["case"]}, seed '
                     f'{worst["seed"]}{", " + where if where else ""}) |')
    bad = df[df['status'] != 'ok']
    if len(bad):
        lines += ['', '## Cases that did not finish', '']
        for _, r in bad.iterrows():
            tail = str(r.get('log_tail') or '').strip().splitlines()[-1:] or ['']
            lines.append(f"- {r['case']} (seed {r['seed']}): {r['status']}: {tail[0][:200]}")
    return '\n'.join(lines) + '\n'


def plots(df, measures, parameters, out_dir):
    from ..plots.figure import subplots
    os.makedirs(out_dir, exist_ok=True)
    ok = df[df['status'] == 'ok']
    for m in measures:
        if not _numeric(ok[m]):
            continue
        v = ok[m].astype(float).dropna()
        if v.empty:
            continue
        fig, ax = subplots(figsize=(5, 3.5))
        ax.hist(v, bins=min(30, max(5, len(v) // 3)))
        ax.set_xlabel(m)
        ax.set_ylabel('cases')
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, f'hist_{_safe(m)}.png'), dpi=90)
        for p in parameters:
            x = ok[p]
            fig, ax = subplots(figsize=(5, 3.5))
            if _numeric(x):
                ax.plot(x.astype(float), ok[m].astype(float), 'o', ms=3)
            else:
                labels = sorted(set(map(str, x)))
                for i, label in enumerate(labels):
                    sel = ok[m][x.astype(str) == label].astype(float)
                    ax.plot([i] * len(sel), sel, 'o', ms=3)
                ax.set_xticks(range(len(labels)), labels)
            ax.set_xlabel(p)
            ax.set_ylabel(m)
            fig.tight_layout()
            fig.savefig(os.path.join(out_dir, f'{_safe(m)}_vs_{_safe(p)}.png'), dpi=90)


def _safe(name):
    return ''.join(c if c.isalnum() else '_' for c in name)
