"""The test boat (tests/plugins/test_boat), a vessel from outside the packages, in its own closed
loop: its law and the generic thrust allocator hold the ordered heading, and its steady speed is
the one its damping gives for the law's surge force (closed form). The graph, the TF tree, the
fuzzing, the cut-short run and determinism take it from the registry with the other vessels."""
import math

import numpy as np

from library_runs import REFERENCE, decoded, library_bag
from vessel_sim import frames
from vessel_sim.config import load_vessel_config


def test_the_boat_turns_to_its_setpoint_and_reaches_the_speed_its_damping_gives(tmp_path):
    msgs = decoded(library_bag(tmp_path, REFERENCE['test_boat'], 20.0))
    odom = msgs['/test_boat/odom']
    q = odom[-1][1].pose.pose.orientation
    heading = frames.marine_from_enu_quaternion([q.x, q.y, q.z, q.w])[2]
    assert abs(math.degrees(heading) - 60.0) < 1.0        # setpoint 1.0472 rad at t = 5 s
    m = load_vessel_config('test_boat')['model']
    a, b, force = m['damping_surge_quadratic'], m['damping_surge_linear'], 80.0   # law default
    u_steady = (-b + math.sqrt(b * b + 4.0 * a * force)) / (2.0 * a)
    assert abs(odom[-1][1].twist.twist.linear.x - u_steady) < 0.02 * u_steady
    thrusts = [list(m.thrust) for _, m in msgs['/test_boat/cmd/thrusters']]
    assert len(thrusts) > 150 and all(len(t) == 2 for t in thrusts)
    assert np.allclose(thrusts[-1], [40.0, 40.0], atol=1.0)      # straight again: an even split
