"""ROV station-keeping plots: track, true errors, thrusts (matplotlib, no ROS)."""
import numpy as np
from matplotlib.patches import Circle

from ..metrics.rov import heading_from_odom, setpoint_from_scenario
from .figure import save, subplots


def station_keeping(series, scenario, out_dir):
    ns = scenario.get('namespace') or '/' + scenario['vessel']
    odom = series[f'{ns}/odom']
    t = odom['t']
    east0, north0, up0, heading0 = setpoint_from_scenario(scenario)
    e, n, u = (odom[f'pose.pose.position.{k}'] for k in 'xyz')
    paths = []

    fig, ax = subplots(figsize=(6, 6))
    ax.plot(e - east0, n - north0, lw=1.0, label='true track (odom)')
    ax.plot(0, 0, 'r+', ms=14, label='setpoint')
    ax.add_patch(Circle((0, 0), 0.5, fill=False, ls='--', color='grey', label='0.5 m'))
    ax.set_xlabel('east offset [m]')
    ax.set_ylabel('north offset [m]')
    ax.set_aspect('equal', adjustable='datalim')
    ax.set_title(f"{scenario['name']}: horizontal track")
    ax.legend(loc='best')
    ax.grid(True, alpha=0.3)
    paths.append(save(fig, out_dir, 'track.png'))

    hdg_err = np.degrees((heading_from_odom(odom) - heading0 + np.pi) % (2 * np.pi) - np.pi)
    fig, axes = subplots(3, 1, figsize=(9, 7), sharex=True)
    axes[0].plot(t, n - north0, label='north')
    axes[0].plot(t, e - east0, label='east')
    axes[0].set_ylabel('horizontal error [m]')
    axes[1].plot(t, -(u - up0), color='C2')
    axes[1].set_ylabel('depth error [m]\n(+ = too deep)')
    axes[2].plot(t, hdg_err, color='C3')
    axes[2].set_ylabel('heading error [deg]')
    axes[2].set_xlabel('time [s]')
    for a in axes:
        a.grid(True, alpha=0.3)
        a.axvline(30.0, color='grey', ls=':', lw=1)
    axes[0].legend(loc='best')
    axes[0].set_title('true errors (from odom); dotted: end of the 30 s settling time')
    paths.append(save(fig, out_dir, 'errors.png'))

    act = series.get(f'{ns}/actuators')
    if act is not None:
        fig, ax = subplots(figsize=(9, 4))
        for k in sorted(k for k in act if k.startswith('thruster_thrust.')):
            ax.plot(act['t'], act[k], lw=1.0, label='F' + str(int(k.split('.')[-1]) + 1))
        ax.set_xlabel('time [s]')
        ax.set_ylabel('produced thrust [N]')
        ax.legend(loc='best', ncol=4)
        ax.grid(True, alpha=0.3)
        ax.set_title('thrusters')
        paths.append(save(fig, out_dir, 'thrusts.png'))
    return paths

