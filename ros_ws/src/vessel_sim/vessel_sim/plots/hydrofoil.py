"""Hydrofoil run plots (matplotlib Agg, no ROS): the time histories of the thesis's figures.

`response` (S1-S9, P-T1, P-U1): CG height and sensor height [ft], pitch and roll [deg], flap
angles [deg] against time, as Figs. 15-30 of the thesis. `seaway` (P-W1, P-W2): the same plus
the vertical acceleration at the CG and the bow [g] and the foil submergences [ft].
"""
import numpy as np

from ..metrics import hydrofoil as hm
from .figure import save, subplots

FT = 0.3048
G = 9.80665


def response(series, scenario, out_dir):
    st = hm._state(series, scenario)
    fig, axes = subplots(3, 1, figsize=(8, 9), sharex=True)
    _height(axes[0], series, scenario, st)
    _attitude(axes[1], st)
    _flaps(axes[2], series, scenario)
    return [_save(fig, out_dir, scenario, 'response')]


def seaway(series, scenario, out_dir):
    st = hm._state(series, scenario)
    fig, axes = subplots(3, 1, figsize=(8, 9), sharex=True)
    _height(axes[0], series, scenario, st)
    _attitude(axes[1], st)
    _flaps(axes[2], series, scenario)
    first = _save(fig, out_dir, scenario, 'response')
    fig, axes = subplots(2, 1, figsize=(8, 6.5), sharex=True)
    for arm, label in ((0.0, 'CG'), (hm.BOW_ARM, 'bow (68 ft fwd)')):
        a = hm.vertical_acceleration(st['t'], st['euler'], st['velocity'], st['rates'],
                                     np.array([arm, 0.0, 0.0]))
        axes[0].plot(st['t'], a / G, label=label, lw=0.8)
    axes[0].set_ylabel('vertical acceleration [g]')
    axes[0].legend(loc='upper right')
    sub = hm.foil_submergence(st, scenario)
    for i, name in enumerate(hm.FLAP_FIELDS):
        axes[1].plot(st['t'], sub[:, i] / FT, label=name, lw=0.8)
    axes[1].axhline(0.0, color='k', lw=0.8)
    axes[1].set_ylabel('foil submergence [ft]')
    axes[1].set_xlabel('time [s]')
    axes[1].legend(loc='upper right', ncol=4, fontsize=8)
    return [first, _save(fig, out_dir, scenario, 'ride')]


def _height(ax, series, scenario, st):
    ax.plot(st['t'], -st['down'] / FT, label='CG above calm water')
    h = series.get(hm._ns(scenario) + '/height')
    if h and 'range' in h:
        ax.plot(h['t'], np.asarray(h['range']) / FT, lw=0.8, label='height sensor')
    ref = [hm._setpoint(scenario, 'height', t, np.nan) for t in st['t']]
    ax.plot(st['t'], np.asarray(ref) / FT, 'k--', lw=0.8, label='setpoint')
    ax.set_ylabel('height [ft]')
    ax.legend(loc='lower right', fontsize=8)
    ax.set_title(scenario.get('description', scenario.get('name', '')), fontsize=9)


def _attitude(ax, st):
    ax.plot(st['t'], np.degrees(st['pitch']), label='pitch (bow up)')
    ax.plot(st['t'], np.degrees(st['roll']), label='roll (stbd down)')
    ax.set_ylabel('angle [deg]')
    ax.legend(loc='upper right', fontsize=8)


def _flaps(ax, series, scenario):
    act = series.get(hm._ns(scenario) + '/actuators')
    if act:
        for f in hm.FLAP_FIELDS:
            if 'flaps.' + f in act:
                ax.plot(act['t'], np.degrees(act['flaps.' + f]), label=f, lw=0.9)
    ax.set_ylabel('flap [deg]')
    ax.set_xlabel('time [s]')
    ax.legend(loc='upper right', ncol=2, fontsize=8)


def _save(fig, out_dir, scenario, what):
    return save(fig, out_dir, f"{scenario.get('name', 'hydrofoil')}_{what}.png", dpi=100)
