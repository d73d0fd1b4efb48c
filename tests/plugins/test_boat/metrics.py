"""The test boat's measures from a run's series: its speed and how well it holds the last heading
setpoint over the last quarter of the run."""
import math

import numpy as np
from vessel_sim.metrics.rov import heading_from_odom    # the project's one, any vessel's odom


def heading_hold(series, scenario):
    ns = scenario.get('namespace') or '/' + scenario['vessel']
    odom = series[f'{ns}/odom']
    heading = heading_from_odom(odom)
    target = [s['fields']['heading'] for s in scenario.get('setpoints', [])
              if s['topic'] == 'setpoint/heading'][-1]
    last = odom['t'] >= 0.75 * float(scenario['duration'])
    error = np.degrees(np.abs((heading[last] - target + np.pi) % (2.0 * np.pi) - np.pi))
    speed = np.hypot(odom['twist.twist.linear.x'], odom['twist.twist.linear.y'])
    return {'heading_error_max_deg': round(float(error.max()), 3) if last.any() else math.nan,
            'speed_mean_mps': round(float(speed.mean()), 3)}
