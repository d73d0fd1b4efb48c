"""Submarine run plots (matplotlib Agg, no ROS): the time histories of the thesis's figures.

`depth_pitch`: depth change [ft, + down], pitch and roll [deg], stern and fairwater plane angles
[deg] (Figs II-4..13, III-8..27). `trim`: the same plus the three tank contents [lb] with the pump
line-up, and the trim controller's heave-velocity and pitch-rate errors (Figs IV-2..16).
"""
import numpy as np

from ..metrics import submarine as sm
from .figure import save, subplots

FT = 0.3048


def depth_pitch(series, scenario, out_dir):
    fig, axes = subplots(3, 1, figsize=(8, 9), sharex=True)
    _response(axes, series, scenario)
    return [_save(fig, out_dir, scenario, 'response')]


def trim(series, scenario, out_dir):
    fig, axes = subplots(5, 1, figsize=(8, 14), sharex=True)
    _response(axes[:3], series, scenario)
    act = sm._actuators(series, scenario)
    ax = axes[3]
    for i, name in enumerate(sm.TANKS):
        ax.plot(act['t'], act[f'tank_water_mass.{i}'] / sm.LB, label=name)
    ax2 = ax.twinx()
    ax2.step(act['t'], act['pump_lineup'], 'k:', where='post', lw=0.8, label='line-up')
    ax2.set_ylim(-0.5, 4.5)
    ax2.set_ylabel('pump line-up')
    ax.set_ylabel('tank water [lb]')
    ax.legend(loc='upper left', fontsize=8)
    ax = axes[4]
    ts = series.get(sm._ns(scenario) + '/trim/status')
    if ts is not None and len(ts['t']):
        ax.plot(ts['t'], np.asarray(ts['heave_velocity_error']) / FT, label='e_w [ft/s]')
        ax.plot(ts['t'], 100.0 * np.asarray(ts['pitch_rate_error']), label='100 e_q [rad/s]')
        ax.legend(loc='upper right', fontsize=8)
    ax.set_ylabel('trim errors')
    ax.set_xlabel('time [s]')
    return [_save(fig, out_dir, scenario, 'trim')]


def _response(axes, series, scenario):
    st, act = sm._state(series, scenario), sm._actuators(series, scenario)
    z0 = st['down'][0]
    axes[0].plot(st['t'], (st['down'] - z0) / FT, label='depth change')
    t_order, order = sm._order(scenario, st['t'][-1], z0)
    if order != z0:
        axes[0].axhline((order - z0) / FT, color='k', ls='--', lw=0.8, label='ordered')
    axes[0].invert_yaxis()
    axes[0].set_ylabel('depth change [ft] (down)')
    axes[0].legend(loc='best', fontsize=8)
    axes[1].plot(st['t'], np.degrees(st['pitch']), label='pitch')
    axes[1].plot(st['t'], np.degrees(st['roll']), label='roll')
    axes[1].set_ylabel('[deg]')
    axes[1].legend(loc='best', fontsize=8)
    for name, label in (('stern_planes', 'stern planes'), ('fairwater_planes', 'fairwater'),
                        ('rudder', 'rudder')):
        axes[2].plot(act['t'], np.degrees(act['surfaces.' + name]), label=label)
    axes[2].set_ylabel('surface angle [deg]')
    axes[2].legend(loc='best', fontsize=8)
    axes[-1].set_xlabel('time [s]')


def _save(fig, out_dir, scenario, what):
    return save(fig, out_dir, f"{scenario.get('name', 'submarine')}_{what}.png", dpi=100)


