"""The thrust allocator's law (vessel_control/controllers/thrust_allocator.py) without ROS, on a
set of two thrusters (surge + yaw) and on the ROV's: the wrench mapped onto the rows the set
pushes, one weight per thruster, a component it cannot push ignored and reported."""
import math

import numpy as np
import pytest
import yaml
from geometry_msgs.msg import WrenchStamped

from vessel_control.controllers.thrust_allocator import ThrustAllocator
from vessel_sim.models.base import ParameterError
from vessel_sim.param_reader import ParamReader
from vessel_sim.runtime.law import LawContext

HALF_BEAM = 0.5
# A catamaran's two propellers 2 m aft of the CG, 0.5 m either side of the centre line, ahead;
# 60 N ahead, 30 N astern
CATAMARAN = {'model': {'thrusters': [
    {'name': 'port', 'position': [-2.0, -HALF_BEAM, 0.0], 'direction': [1.0, 0.0, 0.0],
     'thrust_min': '-30 N', 'thrust_max': '60 N'},
    {'name': 'starboard', 'position': [-2.0, HALF_BEAM, 0.0], 'direction': [1.0, 0.0, 0.0],
     'thrust_min': '-30 N', 'thrust_max': '60 N'}]}}


def allocator(tmp_path, **params):
    """The law on the catamaran's parameter file, its diagnostics' conditions in law.diag."""
    path = tmp_path / 'catamaran.yaml'
    path.write_text(yaml.safe_dump(CATAMARAN))
    reader = ParamReader({'vessel': 'rov', 'params_file': str(path), **params})
    law = ThrustAllocator(reader, LawContext('/cat/thrust_allocator', lambda *a: None,
                                             lambda msg: None))
    reader.finish()
    return law


def wrench(fx=0.0, fy=0.0, fz=0.0, tx=0.0, ty=0.0, tz=0.0):
    """A cmd/wrench in FLU (z up: a torque tz > 0 turns the bow to port)."""
    msg = WrenchStamped()
    msg.wrench.force.x, msg.wrench.force.y, msg.wrench.force.z = fx, fy, fz
    msg.wrench.torque.x, msg.wrench.torque.y, msg.wrench.torque.z = tx, ty, tz
    return msg


def allocate(law, msg, t_ns=100_000_000):
    out = dict(law.tick(t_ns, [('cmd/wrench', msg)]))
    return np.array(out['cmd/thrusters'].thrust), out['cmd/wrench_achieved'].wrench


def test_surge_and_yaw_split_between_the_two_propellers(tmp_path):
    law = allocator(tmp_path)
    # 40 N ahead and 5 N m bow to starboard (FRD N = 5, FLU torque.z = -5):
    # f1 + f2 = 40, b (f1 - f2) = 5
    thrust, achieved = allocate(law, wrench(fx=40.0, tz=-5.0))
    assert thrust == pytest.approx([20.0 + 5.0, 20.0 - 5.0], abs=1e-9)
    assert achieved.force.x == pytest.approx(40.0) and achieved.torque.z == pytest.approx(-5.0)
    assert (achieved.force.y, achieved.force.z, achieved.torque.x, achieved.torque.y) == \
        (0.0, 0.0, 0.0, 0.0)
    assert not law.diag.counts


def test_a_demand_beyond_the_limits_is_scaled_along_its_direction(tmp_path):
    law = allocator(tmp_path)
    # 120 N ahead and 20 N m to port: unconstrained f = (40, 80), beyond 60 N on starboard
    thrust, achieved = allocate(law, wrench(fx=120.0, tz=20.0))
    assert thrust == pytest.approx([30.0, 60.0], abs=1e-9)
    assert achieved.force.x / 120.0 == pytest.approx(achieved.torque.z / 20.0) == \
        pytest.approx(0.75)
    assert law.diag.counts == {'saturated': 1}


def test_components_the_set_cannot_push_are_ignored_and_reported(tmp_path):
    law = allocator(tmp_path)
    thrust, achieved = allocate(law, wrench(fx=10.0, fy=30.0, tx=4.0))
    assert thrust == pytest.approx([5.0, 5.0], abs=1e-9)
    assert achieved.force.y == 0.0 and achieved.torque.x == 0.0
    condition = 'sway/heave force and roll/pitch torque ignored'
    assert law.diag.counts == {condition: 1}
    assert law.diag.messages[condition] == 'the thruster layout controls surge and yaw only'


def test_weights_default_to_one_per_thruster_and_must_be_one_each(tmp_path):
    # two thrusters for two rows: no redundancy, so any positive weights give the one exact
    # answer
    law = allocator(tmp_path, weights=[1.0, 4.0])
    thrust, _ = allocate(law, wrench(fx=40.0, tz=-5.0))
    assert thrust == pytest.approx([25.0, 15.0], abs=1e-9)
    with pytest.raises(ParameterError) as err:
        allocator(tmp_path, weights=[1.0, 1.0, 1.0, 1.0])
    assert err.value.name == 'weights'
    with pytest.raises(ParameterError) as err:
        allocator(tmp_path, weights=[1.0, -1.0])
    assert err.value.name == 'weights' and 'positive' in str(err.value)


def test_the_rov_keeps_its_four_rows_and_its_roll_pitch_report():
    law = ThrustAllocator(ParamReader({'vessel': 'rov'}),
                          LawContext('/rov/thrust_allocator', lambda *a: None, lambda msg: None))
    c = math.cos(math.radians(45.0))
    # 10 N of sway to starboard (FLU -y): F3/F4 share it, (-5, 5) / cos 45 deg
    thrust, achieved = allocate(law, wrench(fy=-10.0, ty=1.0))
    assert thrust == pytest.approx([0.0, 0.0, -5.0 / c, 5.0 / c], abs=1e-9)
    assert achieved.force.y == pytest.approx(-10.0) and achieved.torque.y == 0.0
    assert law.diag.messages == {'roll/pitch torque ignored':
                                 'the thruster layout controls surge, sway, heave and yaw only'}


def test_a_vessel_without_a_thruster_set_is_refused():
    with pytest.raises(ParameterError, match='thruster set') as err:
        ThrustAllocator(ParamReader({'vessel': 'ship'}),
                        LawContext('/ship/thrust_allocator', lambda *a: None, lambda msg: None))
    assert err.value.name == 'vessel'
