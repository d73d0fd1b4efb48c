"""ROV measures from a run's time series (no ROS): station keeping, and the speed trial.

Errors are TRUE errors (from `odom`, ground truth) against the scenario's last pose setpoint,
evaluated after `settle_time` (default 30 s): position error = 3-D distance, heading error
wrapped to +-180 deg. Thrust use from `actuators` (produced thrusts); time saturated = share of
samples with any thruster at (within 1 % of) its limit or flagged saturated.
"""
import math

import numpy as np

from ..config import load_vessel_config
from ..models.thrusters import ThrusterSet


def setpoint_from_scenario(scenario):
    """(east, north, up, heading [rad]) of the last setpoint/pose in the scenario (ENU pose)."""
    sps = [s for s in scenario.get('setpoints', []) if s['topic'].endswith('setpoint/pose')]
    if not sps:
        return None
    pose = sps[-1]['fields'].get('pose', {})
    p, q = pose.get('position', {}), pose.get('orientation', {})
    qx, qy, qz = (q.get(k, 0.0) for k in ('x', 'y', 'z'))
    qw = q.get('w', 1.0)
    yaw_enu = math.atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
    heading = (math.pi / 2.0 - yaw_enu) % (2.0 * math.pi)
    return p.get('x', 0.0), p.get('y', 0.0), p.get('z', 0.0), heading


def heading_from_odom(o):
    qx, qy, qz, qw = (o[f'pose.pose.orientation.{k}'] for k in 'xyzw')
    yaw_enu = np.arctan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz))
    return np.mod(np.pi / 2.0 - yaw_enu, 2.0 * np.pi)


HOLD_MEASURES = ('position_error_rms_m', 'position_error_max_m', 'horizontal_error_max_m',
                 'depth_error_max_m', 'heading_error_rms_deg', 'heading_error_max_deg')


def station_keeping(series, scenario, settle_time=30.0):
    ns = scenario.get('namespace') or '/' + scenario['vessel']
    odom = series[f'{ns}/odom']
    east0, north0, up0, heading0 = setpoint_from_scenario(scenario)
    after = odom['t'] >= settle_time
    out = {'settle_time_s': settle_time}
    if not after.any():   # the run ended before the settling time: the hold is not measured
        out.update(dict.fromkeys(HOLD_MEASURES, math.nan))
    else:
        de = odom['pose.pose.position.x'][after] - east0
        dn = odom['pose.pose.position.y'][after] - north0
        du = odom['pose.pose.position.z'][after] - up0
        pos = np.sqrt(de ** 2 + dn ** 2 + du ** 2)
        hdg = np.degrees(np.abs((heading_from_odom(odom)[after] - heading0 + np.pi) %
                                (2 * np.pi) - np.pi))
        out.update(zip(HOLD_MEASURES, (
            _r(np.sqrt(np.mean(pos ** 2))), _r(pos.max()), _r(np.sqrt(de ** 2 + dn ** 2).max()),
            _r(np.abs(du).max()), _r(np.sqrt(np.mean(hdg ** 2))), _r(hdg.max()))))
    act = series.get(f'{ns}/actuators')
    if act is not None:
        thrusts = np.array([act[k] for k in sorted(act) if k.startswith('thruster_thrust.')])
        flags = np.array([act[k] for k in sorted(act) if k.startswith('thruster_saturated.')])
        overrides = {f'model.{k}': v for k, v in (scenario.get('model') or {}).items()}
        thrusters = ThrusterSet(load_vessel_config('rov', overrides=overrides)['model']
                                ['thrusters'])
        at_limit = (thrusts >= 0.99 * thrusters.thrust_max[:, None]) | \
            (thrusts <= 0.99 * thrusters.thrust_min[:, None])
        flagged = np.any(flags > 0.5, axis=0) if flags.size else False
        saturated = np.any(at_limit, axis=0) | flagged
        out.update({
            'thrust_mean_abs_n': [_r(v) for v in np.mean(np.abs(thrusts), axis=1)],
            'thrust_max_abs_n': [_r(v) for v in np.max(np.abs(thrusts), axis=1)],
            'time_saturated_fraction': _r(float(np.mean(saturated))),
        })
    return out


REPORT_MAX_SPEED = 0.8     # [m/s] the report's maximum speed (docs/rov.md#source-study)


def speed_trial(series, scenario, window=5.0):
    """Open-loop speed run in calm water (docs/rov.md#scenarios), from the ground-truth `state`:
    the top forward speed (surge, here also the speed through the water) and the top speed over
    ground (with the sideways drift), the mean forward speed and its rate of change over the last
    `window` seconds, the time to 90 % of the top speed, the distance run, the depth change, and
    the top speed against the report's 0.8 m/s."""
    ns = scenario.get('namespace') or '/' + scenario['vessel']
    s = series[f'{ns}/state']
    t, surge = s['t'], s['surge']
    top = float(np.max(surge))
    last = t >= t[-1] - window
    return {
        'top_speed_m_s': _r(top),
        'top_speed_over_ground_m_s': _r(np.max(s['speed_over_ground'])),
        'final_speed_m_s': _r(np.mean(surge[last])),
        'final_acceleration_m_s2': _r(np.polyfit(t[last], surge[last], 1)[0]),
        'time_to_90_percent_s': _r(t[np.argmax(surge >= 0.9 * top)] - t[0]),
        'distance_m': _r(math.hypot(s['north'][-1] - s['north'][0], s['east'][-1] - s['east'][0])),
        'depth_change_m': _r(s['down'][-1] - s['down'][0]),
        'report_max_speed_m_s': REPORT_MAX_SPEED,
        'top_speed_over_report': _r(top / REPORT_MAX_SPEED),
    }


def _r(v):
    return round(float(v), 4)
