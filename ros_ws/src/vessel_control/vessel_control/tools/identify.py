"""Nomoto K and T of the ship from its own zig-zags, per speed (library mode: model + RK4).

    scripts/identify [--speeds 8 12 22] [--angles 10 20] [--set model.B3=-230]

Prints one line per speed and zig-zag: K [1/s], T [s] and the nondimensional K' = K L/U,
T' = T U/L that the heading autopilot takes (vessel_control heading node, k_prime/t_prime).
"""
import argparse
import sys

import yaml

from vessel_sim.config import load_vessel_config
from vessel_sim.environment.world import Environment
from vessel_sim.manoeuvres import ZigZag, run
from vessel_sim.parameters import ParameterError
from vessel_sim.models.ship import ShipModel

from ..laws.nomoto import identify

KNOT = 1852.0 / 3600.0


def identify_speed(model, speed_kn, angle, env=None):
    """Nomoto fit of an angle/angle zig-zag at a speed in knots."""
    speed = speed_kn * KNOT
    duration = 35.0 * model.L / speed     # about 3 zig-zag periods of 11 ship lengths
    s = run(model, env or Environment({}), ZigZag(angle, angle, 'starboard'), {'u': speed},
            duration)
    st, act = s['/ship/state'], s['/ship/actuators']
    return identify(st['t'], st['yaw_rate'], act['surfaces.rudder']), speed


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--speeds', type=float, nargs='+', default=[8.0, 12.0, 22.0])
    ap.add_argument('--angles', type=float, nargs='+', default=[10.0, 20.0])
    ap.add_argument('--set', action='append', default=[], metavar='KEY=VALUE')
    args = ap.parse_args(argv)
    try:
        overrides = {}
        for item in args.set:
            key, _, value = item.partition('=')
            overrides[key] = yaml.safe_load(value)
        model = ShipModel(load_vessel_config('ship', overrides=overrides)['model'])
        print(f"{'speed':>6} {'zigzag':>7} {'K [1/s]':>9} {'T [s]':>8} {'K_prime':>8} "
              f"{'T_prime':>8}")
        for v in args.speeds:
            for a in args.angles:
                nm, speed = identify_speed(model, v, a)
                kp, tp = nm.nondimensional(speed, model.L)
                print(f'{v:5.1f}kn {a:3.0f}/{a:<3.0f} {nm.K:9.4f} {nm.T:8.1f} {kp:8.3f} '
                      f'{tp:8.3f}')
    except (ParameterError, ValueError) as e:
        print(f'identify: {e}', file=sys.stderr)
        return 2
    return 0


if __name__ == '__main__':
    sys.exit(main())
