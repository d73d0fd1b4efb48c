"""Hydrofoil run measures: step and recovery responses, flap saturation, seaway ride. No ROS.

Core functions take plain arrays (SI, rad). The scenario entry points take a run's `series`
(topic -> field -> array) and the scenario dict and return a flat dict (SI, angles also in deg):

    height_step, pitch_recovery, roll_recovery, roll_command, heave_disturbance, seaway

Definitions (step-response conventions, as MATLAB stepinfo): a response leaves y0 and ends at
y_final = mean of the last 10 % of the run; progress s = (y - y0) / (y_final - y0):
- rise time: from s = 0.1 to s = 0.9 (first crossings);
- overshoot: max(s) - 1, in % of the change (0 if never beyond the final value);
- settling time: the last instant |y - y_final| exceeds 2 % of |y_final - y0| (nan if the run
  ends outside the band: still moving);
- steady offset: y_final - y_ref (the pure proportional laws leave small offsets);
- time at flap limit: total time each flap is within 1e-6 rad of +-flap_limit;
- in waves: RMS vertical acceleration (earth axes) at the CG and at the bow (the height sensor,
  68 ft forward), from the ground-truth `state` velocities; RMS error of the CG height above calm
  water; broaching count = number of times any foil centre leaves the local water surface
  (recomputed from the recorded state and the scenario's seeded sea).
"""
import math

import numpy as np

from ..config import load_vessel_config
from ..environment.world import Environment
from ..models.equations import rotation_ned_from_body
from ..models.hydrofoil import HydrofoilModel

FLAP_FIELDS = ('forward', 'aft_mid', 'aft_port', 'aft_starboard')
SETPOINT_TOPIC = 'setpoint/height_pitch_roll'
BOW_ARM = 68.0 * 0.3048       # height sensor station, LXH


# ---- core measures on arrays ---------------------------------------------------------------------
def response(t, y, y0, y_ref, t_start=0.0, band=0.02):
    """Rise time, overshoot [%], settling time (from t_start) and steady offset of y(t)."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    after = t >= t_start
    t, y = t[after], y[after]
    y_final = float(np.mean(y[t >= t[0] + 0.9 * (t[-1] - t[0])]))
    out = {'steady_offset': y_final - y_ref}
    change = y_final - y0
    if abs(change) < 1e-12:
        return dict(out, rise_time=math.nan, overshoot_pct=math.nan, settling_time=math.nan)
    s = (y - y0) / change
    t10, t90 = _first_crossing(t, s, 0.1), _first_crossing(t, s, 0.9)
    out['rise_time'] = t90 - t10
    peak = int(np.argmax(s))
    # a peak beyond the band at the end of the record is not reached (a run cut short)
    out['overshoot_pct'] = math.nan if peak == s.size - 1 and s[peak] > 1.0 + band else \
        max(0.0, float(s[peak]) - 1.0) * 100.0
    out['settling_time'] = settling_time(t, y - y_final, band * abs(change), t_start)
    return out


def settling_time(t, error, band, t_start=0.0):
    """Time from t_start after which |error| stays within band; nan if it never settles."""
    outside = np.nonzero(np.abs(error) > band)[0]
    if outside.size == 0:
        return 0.0
    if outside[-1] == len(t) - 1:
        return math.nan           # not settled within the run
    return float(t[outside[-1] + 1] - t_start)


def _first_crossing(t, s, level):
    idx = np.nonzero(s >= level)[0]
    if idx.size == 0:
        return math.nan
    i = int(idx[0])
    if i == 0:
        return float(t[0])
    return float(t[i - 1] + (level - s[i - 1]) / (s[i] - s[i - 1]) * (t[i] - t[i - 1]))


def time_at_limit(t, flap, limit, tol=1e-6):
    """Total time [s] a flap spends at +-limit (sample-and-hold between samples)."""
    return time_true(t, np.abs(np.asarray(flap, float)) >= limit - tol)


def time_true(t, flags):
    """Total time [s] a boolean series is True (sample-and-hold between samples)."""
    t, flags = np.asarray(t, float), np.asarray(flags, bool)
    return float(np.sum(np.diff(t)[flags[:-1]])) if len(t) > 1 else 0.0


def vertical_acceleration(t, euler, velocity, rates, arm):
    """Earth vertical acceleration (up positive) of the body point `arm` (FRD) from the body
    velocities: d/dt of -[R (v + w x arm)]_z."""
    t = np.asarray(t, float)
    vz = np.empty(len(t))
    for i in range(len(t)):
        R = rotation_ned_from_body(*euler[i])
        vz[i] = -(R[2] @ (velocity[i] + np.cross(rates[i], arm)))
    return np.gradient(vz, t)


def rms(x):
    x = np.asarray(x, float)
    return float(np.sqrt(np.mean(x * x))) if x.size else math.nan


def count_broaching(out_of_water):
    """Number of rising edges of a boolean series (True = some foil out of the water)."""
    b = np.asarray(out_of_water, bool)
    if b.size == 0:
        return 0
    return int(b[0]) + int(np.count_nonzero(b[1:] & ~b[:-1]))


# ---- scenario entry points ----------------------------------------------------------------------
def height_step(series, scenario):
    """S1, S2, S7, S8, S9: CG height (and sensor height) response to the height setpoint."""
    st = _state(series, scenario)
    h = -st['down']
    ref = _setpoint(scenario, 'height', st['t'][-1], h[0])
    out = _prefixed('height_', response(st['t'], h, h[0], ref))
    out['height_step_ft'] = (ref - h[0]) / 0.3048
    sensor = series.get(_ns(scenario) + '/height')
    if sensor and len(sensor.get('range', ())) > 1:    # the thesis plots the sensor height h_S
        hs = np.asarray(sensor['range'], float)
        out.update(_prefixed('sensor_height_', response(sensor['t'], hs, hs[0], ref)))
    return dict(out, **_flap_metrics(series, scenario), **_common(st, scenario))


def pitch_recovery(series, scenario):
    """S3, S4: pitch recovery from the initial offset towards the pitch setpoint."""
    return _attitude(series, scenario, 'pitch', 0.0)


def roll_recovery(series, scenario):
    """S5, S6: roll recovery."""
    return _attitude(series, scenario, 'roll', 0.0)


def roll_command(series, scenario):
    """P-T1: roll setpoint step (at its stamp); sideslip, yaw rate and heading change at the end."""
    st = _state(series, scenario)
    t_step = min((sp['t'] for sp in _setpoints(scenario) if 'roll' in sp['fields']
                  and sp['fields']['roll'] != 0.0), default=0.0)
    ref = _setpoint(scenario, 'roll', st['t'][-1], 0.0)
    i0 = int(np.searchsorted(st['t'], t_step))
    out = _prefixed('roll_', response(st['t'], st['roll'], st['roll'][i0], ref, t_start=t_step))
    beta = np.arctan2(st['sway'], st['surge'])
    out.update(final_sideslip_deg=math.degrees(beta[-1]),
               final_yaw_rate_deg_s=math.degrees(st['yaw_rate'][-1]),
               heading_change_deg=math.degrees(np.unwrap(st['heading'])[-1] - st['heading'][0]))
    return dict(out, **_flap_metrics(series, scenario), **_common(st, scenario))


def heave_disturbance(series, scenario):
    """P-U1: initial heave velocity; the height deviation and its recovery."""
    st = _state(series, scenario)
    h = -st['down']
    ref = _setpoint(scenario, 'height', st['t'][-1], h[0])
    t = st['t']
    dev = h - ref
    k = int(np.argmax(np.abs(dev)))
    out = {'peak_height_deviation': float(dev[k]), 'peak_height_deviation_ft': dev[k] / 0.3048,
           'time_of_peak': float(t[k] - t[0]),
           'settling_time': settling_time(t, dev, 0.02 * abs(dev[k]), t[0]),
           'steady_offset': float(np.mean(dev[t >= t[0] + 0.9 * (t[-1] - t[0])]))}
    return dict(out, **_flap_metrics(series, scenario), **_common(st, scenario))


def seaway(series, scenario):
    """P-W1, P-W2: ride in waves (the first `settle` = 5 s left out of the RMS values)."""
    st = _state(series, scenario)
    keep = st['t'] >= st['t'][0] + 5.0
    h = -st['down']
    ref = np.array([_setpoint(scenario, 'height', ti, h[0]) for ti in st['t']])
    a_cg = vertical_acceleration(st['t'], st['euler'], st['velocity'], st['rates'], np.zeros(3))
    a_bow = vertical_acceleration(st['t'], st['euler'], st['velocity'], st['rates'],
                                  np.array([BOW_ARM, 0.0, 0.0]))
    out = {'rms_vertical_acceleration_cg': rms(a_cg[keep] - np.mean(a_cg[keep])),
           'rms_vertical_acceleration_bow': rms(a_bow[keep] - np.mean(a_bow[keep])),
           'rms_height_error': rms((h - ref)[keep]),
           'rms_pitch_deg': math.degrees(rms(st['pitch'][keep] - np.mean(st['pitch'][keep]))),
           'rms_roll_deg': math.degrees(rms(st['roll'][keep]))}
    out['rms_vertical_acceleration_cg_g'] = out['rms_vertical_acceleration_cg'] / 9.80665
    out['rms_height_error_ft'] = out['rms_height_error'] / 0.3048
    return dict(out, **_flap_metrics(series, scenario), **_common(st, scenario))


# ---- helpers ------------------------------------------------------------------------------------
def _attitude(series, scenario, key, default_ref):
    st = _state(series, scenario)
    ref = _setpoint(scenario, key, st['t'][-1], default_ref)
    out = _prefixed(key + '_', response(st['t'], st[key], st[key][0], ref))
    out[key + '_initial_deg'] = math.degrees(st[key][0])
    out[key + '_steady_offset_deg'] = math.degrees(out[key + '_steady_offset'])
    return dict(out, **_flap_metrics(series, scenario), **_common(st, scenario))


def _prefixed(prefix, d):
    return {prefix + k: v for k, v in d.items()}


def _ns(scenario):
    return scenario.get('namespace') or '/' + scenario.get('vessel', 'hydrofoil')


def _state(series, scenario):
    s = series[_ns(scenario) + '/state']
    st = {k: np.asarray(s[k], float) for k in ('north', 'east', 'down', 'roll', 'pitch',
                                                'heading', 'surge', 'sway', 'heave', 'roll_rate',
                                                'pitch_rate', 'yaw_rate')}
    st['t'] = np.asarray(s['t'], float)
    st['euler'] = np.column_stack([st['roll'], st['pitch'], st['heading']])
    st['velocity'] = np.column_stack([st['surge'], st['sway'], st['heave']])
    st['rates'] = np.column_stack([st['roll_rate'], st['pitch_rate'], st['yaw_rate']])
    return st


def _setpoints(scenario):
    return [sp for sp in (scenario.get('setpoints') or []) if sp.get('topic') == SETPOINT_TOPIC]


def _setpoint(scenario, key, t, default):
    """The setpoint value of `key` in force at time t (the newest stamped <= t)."""
    value = default
    for sp in sorted(_setpoints(scenario), key=lambda sp: sp.get('t', 0.0)):
        if sp.get('t', 0.0) <= t and key in (sp.get('fields') or {}):
            value = float(sp['fields'][key])
    return value


def _vessel_config(scenario):
    overrides = {'model.' + k: v for k, v in (scenario.get('model') or {}).items()}
    return load_vessel_config('hydrofoil', overrides=overrides)


def _flap_metrics(series, scenario):
    act = series.get(_ns(scenario) + '/actuators')
    if not act or 'flaps.forward' not in act:
        return {}
    limit = float(_vessel_config(scenario)['model']['flap_limit'])
    out = {f'time_at_flap_limit_{f}': time_at_limit(act['t'], act['flaps.' + f], limit)
           for f in FLAP_FIELDS}
    out['max_flap_forward_deg'] = math.degrees(float(np.max(np.abs(act['flaps.forward']))))
    out['max_flap_aft_mid_deg'] = math.degrees(float(np.max(np.abs(act['flaps.aft_mid']))))
    return out


def foil_submergence(st, scenario):
    """Depth of each foil centre below the local surface (n x 4, FOILS order) along a recorded
    state, in the scenario's seeded sea (params-file environment + scenario environment)."""
    cfg = _vessel_config(scenario)
    model = HydrofoilModel(cfg['model'])
    env_cfg = dict(cfg.get('environment') or {})
    env_cfg.update(scenario.get('environment') or {})
    env = Environment(env_cfg, seed=int(scenario.get('seed', 0)))
    x = np.zeros(model.state_size)
    sub = np.empty((len(st['t']), 4))
    for i, t in enumerate(st['t']):
        x[0:3] = st['north'][i], st['east'][i], st['down'][i]
        x[3:6] = st['euler'][i]
        sub[i] = model.submergence(t, x, env)
    return sub


def _common(st, scenario):
    """Broaching count and foil-submergence minimum from the recorded state and the sea."""
    sub = foil_submergence(st, scenario)
    out_of_water = np.any(sub <= 0.0, axis=1)
    return {'broaching_count': count_broaching(out_of_water),
            'time_broached': time_true(st['t'], out_of_water),
            'min_foil_submergence': float(np.min(sub)),
            'min_forward_foil_submergence_ft': float(np.min(sub[:, 0])) / 0.3048}
