"""Plots of container-ship manoeuvres: the track to scale with the ship's outline, and the time
histories a naval architect reads (heading, rate of turn, rudder, speed, shaft). Matplotlib Agg,
no ROS; signature (series, scenario, out_dir) -> [png paths]."""
import math

import numpy as np

from ..metrics import ship as metrics
from .figure import save, subplots

# plan-view outline in ship lengths / beams (bow at +0.5 L), body FRD x, y
_OUTLINE_X = np.array([0.5, 0.42, 0.3, -0.4, -0.5, -0.5, -0.4, 0.3, 0.42, 0.5])
_OUTLINE_Y = np.array([0.0, 0.35, 0.5, 0.5, 0.35, -0.35, -0.5, -0.5, -0.35, 0.0])


def _outline(ax, north, east, heading, length, breadth):
    x, y = _OUTLINE_X * length, _OUTLINE_Y * breadth
    c, s = math.cos(heading), math.sin(heading)
    ax.fill(east + s * x + c * y, north + c * x - s * y, color='0.3', alpha=0.6, lw=0)


def _dims(scenario):
    from ..config import load_vessel_config
    cfg = load_vessel_config(scenario.get('vessel', 'ship'),
                             overrides={f'model.{k}': v
                                        for k, v in (scenario.get('model') or {}).items()})
    return cfg['model']['length'], cfg['model']['breadth']


def track(series, scenario, out_dir):
    ns = metrics._ns(scenario)
    st = series[ns + '/state']
    length, breadth = _dims(scenario)
    fig, ax = subplots(figsize=(7, 7))
    ax.plot(st['east'], st['north'], 'b-', lw=1)
    t = st['t']
    every = max(1, int(np.searchsorted(t, t[0] + 60.0)))   # an outline each minute
    for i in range(0, len(t), every):
        _outline(ax, st['north'][i], st['east'][i], st['heading'][i], length, breadth)
    ax.set_aspect('equal')
    ax.set_xlabel('east [m]')
    ax.set_ylabel('north [m]')
    ax.set_title(scenario.get('description', 'track')[:90], fontsize=8)
    ax.grid(True, lw=0.3)
    path = save(fig, out_dir, 'track.png')
    return path


def histories(series, scenario, out_dir):
    ns = metrics._ns(scenario)
    st, act = series[ns + '/state'], series[ns + '/actuators']
    t = st['t']
    psi = np.degrees(np.unwrap(st['heading']))
    rows = [('heading change [deg]', t, psi - psi[0]),
            ('rate of turn [deg/s]', t, np.degrees(st['yaw_rate'])),
            ('rudder [deg] (+ stbd)', act['t'], np.degrees(act['surfaces.rudder'])),
            ('surge speed [kn]', t, st['surge'] / metrics.KNOT),
            ('shaft [rpm]', act['t'], act['shaft_speed'] * 60.0 / (2 * math.pi))]
    fig, axes = subplots(len(rows), 1, figsize=(8, 10), sharex=True)
    for ax, (label, x, y) in zip(axes, rows):
        ax.plot(x, y, lw=1)
        ax.set_ylabel(label, fontsize=8)
        ax.grid(True, lw=0.3)
    axes[-1].set_xlabel('time [s]')
    path = save(fig, out_dir, 'histories.png')
    return path


def manoeuvre(series, scenario, out_dir):
    """Track and time histories (turning circle, zig-zag, stopping, autopilot runs)."""
    return [track(series, scenario, out_dir), histories(series, scenario, out_dir)]


def spiral(series, scenario, out_dir):
    """Steady rate of turn against rudder angle, plus the time histories."""
    m = metrics.spiral(series, scenario)
    fig, ax = subplots(figsize=(6, 5))
    ax.plot(m['rudder_deg'], m['steady_yaw_rate_deg_s'], 'o-', label='each step')
    unsettled = [i for i, ok in enumerate(m['settled']) if ok is False]
    if unsettled:
        ax.plot([m['rudder_deg'][i] for i in unsettled],
                [m['steady_yaw_rate_deg_s'][i] for i in unsettled], 'rx', ms=10,
                label='unsettled: still moving at its end')
    ax.legend(fontsize=8)
    ax.set_xlabel('rudder [deg] (+ starboard)')
    ax.set_ylabel('steady rate of turn [deg/s]')
    ax.axhline(0.0, color='k', lw=0.5)
    ax.axvline(0.0, color='k', lw=0.5)
    ax.grid(True, lw=0.3)
    path = save(fig, out_dir, 'spiral.png')
    return [path, histories(series, scenario, out_dir)]
