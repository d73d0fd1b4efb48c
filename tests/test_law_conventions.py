"""The conventions every Law follows, held by Law itself (vessel_sim/runtime/law.py) and tested
without ROS, through Law.tick and the library loop's LawRunner: nothing is published before
every input but the setpoints has had a message accepted; an invalid IMU orientation is reported
and the last valid one held; outputs left unstamped get the tick's stamp, stamped ones keep
theirs; a law binds to its vessel through `vessel_config`; the replayed commands are message
objects that serialize to the recorded bytes; the control maths is `update(t, ...)`."""
import inspect
import math

import pytest
from geometry_msgs.msg import TwistWithCovarianceStamped
from sensor_msgs.msg import FluidPressure, Imu, Range
from vessel_msgs.msg import ControlSurfaces, ThrusterCommand

from vessel_control.controllers.depth_pitch import DepthPitch
from vessel_control.controllers.heading import Heading
from vessel_control.laws.allocation import ThrustAllocator
from vessel_control.laws.foil_height import FoilHeightLaw
from vessel_control.laws.heading import HeadingAutopilot
from vessel_control.laws.lqr_depth_pitch import DepthPitchLQR
from vessel_control.laws.station_keeping import StationKeepingLaw
from vessel_control.laws.trim import TrimController
from vessel_control.laws.vertical_overshoot import VerticalOvershoot
from vessel_sim import frames, manoeuvres, registry
from vessel_sim.registry import path_of
from vessel_sim.bag.stamps import cdr_stamp_ns
from vessel_sim.bag.writer import BagWriter
from vessel_sim.config import load_vessel_config, params_dir
from vessel_sim.parameters import ParameterError, ParamReader
from vessel_sim.runtime.cdr import serialize
from vessel_sim.runtime.diagnostics import OK, WARN
from vessel_sim.runtime.engine import LawRunner
from vessel_sim.runtime.law import Law, LawContext, stamp, stamp_ns
from vessel_sim.runtime.replay_commands import ReplayCommands

MS = 1_000_000
RECORDED = 12_345 * MS          # a stamp an output already carries (a replayed command's)
ATTITUDE = (0.05, -0.1, 1.2)    # roll, pitch, heading [rad]


class Shell:
    """What a shell gives a law: its diagnostics and log, collected."""

    def __init__(self):
        self.diagnostics, self.logs = [], []

    def context(self, name='/v/law'):
        return LawContext(name, lambda level, text: self.logs.append(text),
                          self.diagnostics.append)

    def statuses(self, condition):
        """(level, message) of `condition` in every DiagnosticArray published so far."""
        return [(s.level, s.message) for d in self.diagnostics for s in d.status
                if s.name.endswith(f': {condition}')]


def make(law_class, shell, **params):
    reader = ParamReader(params)
    law = law_class(reader, shell.context())
    reader.finish()
    return law


def imu(t_ns, attitude=ATTITUDE, quaternion=None, provided=True, yaw_rate=0.0):
    msg = Imu()
    msg.header.stamp = stamp(t_ns)
    o = msg.orientation
    o.x, o.y, o.z, o.w = quaternion or frames.enu_quaternion_from_marine(*attitude)
    msg.orientation_covariance[0] = 0.0 if provided else -1.0
    msg.angular_velocity.z = yaw_rate
    msg.linear_acceleration.z = 9.81
    return msg


def ranged(t_ns, value):
    msg = Range(range=value)
    msg.header.stamp = stamp(t_ns)
    return msg


class Probe(Law):
    """A law with a setpoint input, a plain input that rejects non-finite ranges and an IMU; it
    publishes one message unstamped and one carrying a stamp of its own."""
    node_name = 'probe'

    def __init__(self, params, context):
        super().__init__(params, context)
        self.setpoints = self.schedule('setpoint', Range)
        self.subscribe('range', Range, self._on_range)
        self.orientation = self.subscribe_imu('imu', self._on_imu)
        self.publish('out', Range)
        self.publish('kept', Range)
        self.computed = []
        self.yaw_rates = []

    def _on_range(self, msg):
        if not math.isfinite(msg.range):
            return self.reject('range invalid', f'range {msg.range}')
        self.range = msg.range

    def _on_imu(self, msg):
        self.yaw_rates.append(msg.angular_velocity.z)

    def compute(self, t_ns):
        self.computed.append(t_ns)
        kept = Range(range=self.range)
        kept.header.stamp = stamp(RECORDED)
        return [('out', Range(range=self.range)), ('kept', kept)]


def test_nothing_is_computed_or_published_before_every_input_but_the_setpoints_is_heard():
    law = make(Probe, Shell())
    assert law.tick(0, [('setpoint', ranged(0, 1.0))]) == []
    assert law.tick(100 * MS, [('range', ranged(100 * MS, 2.0))]) == []
    assert law.computed == []
    out = law.tick(200 * MS, [('imu', imu(200 * MS))])
    assert [topic for topic, _ in out] == ['out', 'kept'] and law.computed == [200 * MS]
    assert law.tick(300 * MS, []) != []          # heard once is enough


def test_a_rejected_message_is_reported_and_does_not_count_as_heard():
    shell = Shell()
    law = make(Probe, shell)
    assert law.tick(0, [('range', ranged(0, math.inf)), ('imu', imu(0))]) == []
    assert shell.statuses('range invalid')[-1] == (WARN, 'range inf')
    out = law.tick(100 * MS, [('range', ranged(100 * MS, 3.0))])
    assert out and out[0][1].range == 3.0
    law.tick(200 * MS, [('range', ranged(200 * MS, math.nan))])
    assert law.range == 3.0                      # the last valid value is held


def test_outputs_left_unstamped_get_the_tick_and_stamped_ones_keep_their_stamp():
    law = make(Probe, Shell())
    out = dict(law.tick(1_500 * MS, [('range', ranged(0, 2.0)), ('imu', imu(0))]))
    assert stamp_ns(out['out'].header.stamp) == 1_500 * MS
    assert stamp_ns(out['kept'].header.stamp) == RECORDED


@pytest.mark.parametrize('sample, problem', [
    (dict(quaternion=(math.nan, 0.0, 0.0, 1.0)), 'non-finite quaternion'),
    (dict(quaternion=(0.0, 0.0, 0.0, 2.0)), 'not a unit quaternion'),
    (dict(provided=False), 'not provided'),
])
def test_an_invalid_orientation_is_reported_and_the_last_valid_one_held(sample, problem):
    shell = Shell()
    law = make(Probe, shell)
    law.tick(0, [('range', ranged(0, 1.0)), ('imu', imu(0))])
    held = law.orientation.euler
    assert held == pytest.approx(ATTITUDE)
    assert law.tick(100 * MS, [('imu', imu(100 * MS, yaw_rate=0.3, **sample))])
    assert law.orientation.euler == held and not law.orientation.fresh
    assert law.yaw_rates == [0.0, 0.3]           # the rest of the sample is still used
    level, message = shell.statuses('orientation invalid')[-1]
    assert level == WARN and problem in message and 'last valid one held' in message
    law.tick(200 * MS, [('imu', imu(200 * MS, attitude=(0.0, 0.0, 2.0)))])
    assert law.orientation.fresh and law.orientation.euler == pytest.approx((0.0, 0.0, 2.0))
    law.diag.publish(200 * MS)
    assert shell.statuses('orientation invalid')[-1] == (OK, 'ok')


def test_an_imu_without_a_valid_orientation_yet_is_not_heard():
    shell = Shell()
    law = make(Probe, shell)
    assert law.tick(0, [('range', ranged(0, 1.0)), ('imu', imu(0, provided=False))]) == []
    assert law.yaw_rates == [] and 'none valid yet' in shell.statuses('orientation invalid')[-1][1]
    assert law.tick(100 * MS, [('imu', imu(100 * MS))]) != []


def test_the_library_runner_publishes_the_law_outputs_stamped_as_the_graph():
    published = []
    law = make(Probe, Shell())
    runner = LawRunner(law, '/v/probe', '/v', lambda topic, out: published.append((topic, out)))
    runner.inbox('/v/range', 0, ranged(0, 4.0))
    runner.tick(0)
    assert published == []                       # the IMU is not heard yet
    runner.inbox('/v/imu', 50 * MS, imu(50 * MS))
    runner.tick(100 * MS)
    assert [(topic, cdr_stamp_ns(out.data)) for topic, out in published] == \
        [('/v/out', 100 * MS), ('/v/kept', RECORDED)]
    assert published[0][1].message().range == 4.0


class Bound(Law):
    node_name = 'bound'

    def __init__(self, params, context):
        super().__init__(params, context)
        self.config = self.vessel_config('submarine')

    def compute(self, t_ns):
        return []


def test_a_law_binds_to_any_registered_vessel_and_its_params_file(tmp_path):
    assert make(Bound, Shell()).config == load_vessel_config('submarine')
    for name in registry.names():
        assert make(Bound, Shell(), vessel=name).config == load_vessel_config(name)
    with pytest.raises(ParameterError, match="'vessel' = 'dinghy'"):
        make(Bound, Shell(), vessel='dinghy')
    with pytest.raises(ParameterError, match="'params_file'"):
        make(Bound, Shell(), params_file=str(tmp_path / 'missing.yaml'))
    # a real law reads its defaults from the file it is given
    ship = tmp_path / 'ship.yaml'
    with open(path_of(registry.vessel('ship').params, params_dir())) as f:
        ship.write_text(f.read().replace('\n  length:', '\n  length: 150.0 #', 1))
    assert make(Heading, Shell()).law.length != 150.0
    assert make(Heading, Shell(), params_file=str(ship)).law.length == 150.0
    # bound to a vessel whose file lacks what it reads: an error naming the parameter
    with pytest.raises(ParameterError, match="'vessel' = 'rov'.*model.length, which heading"):
        make(Heading, Shell(), vessel='rov')


def dvl(t_ns, surge):
    msg = TwistWithCovarianceStamped()
    msg.header.stamp = stamp(t_ns)
    msg.twist.twist.linear.x = surge
    return msg


def test_the_heading_autopilot_waits_for_its_sensors_and_holds_the_last_valid_heading():
    shell = Shell()
    law = make(Heading, shell)
    assert law.tick(0, [('imu/data', imu(0))]) == []
    assert law.tick(100 * MS, [('dvl', dvl(100 * MS, math.nan))]) == []     # not a speed
    out = law.tick(200 * MS, [('dvl', dvl(200 * MS, 11.0))])
    assert len(out) == 1 and out[0][0] == 'cmd/control_surfaces'
    assert isinstance(out[0][1], ControlSurfaces)
    assert stamp_ns(out[0][1].header.stamp) == 200 * MS
    law.tick(300 * MS, [('imu/data', imu(300 * MS, provided=False))])
    assert law.hold == pytest.approx(ATTITUDE[2])
    assert law.orientation.euler[2] == pytest.approx(ATTITUDE[2])
    assert shell.statuses('orientation invalid')


def test_the_depth_autopilot_publishes_no_plane_order_before_its_sensors():
    law = make(DepthPitch, Shell())
    pressure = FluidPressure(fluid_pressure=101325.0 + 1025.0 * 9.80665 * 100.0)
    assert law.tick(0, [('imu/data', imu(0, attitude=(0.0, 0.0, 0.0))),
                        ('pressure', pressure)]) == []
    out = law.tick(100 * MS, [('dvl', dvl(100 * MS, 7.7))])
    assert [topic for topic, _ in out] == ['cmd/control_surfaces']
    assert law.hold_depth == pytest.approx(100.0)


def test_replayed_commands_are_messages_with_the_recorded_bytes_and_stamps(tmp_path):
    writer = BagWriter(str(tmp_path / 'bag'))
    writer.add_topic('/rov/cmd/thrusters', 'vessel_msgs/msg/ThrusterCommand')
    recorded = []
    for t_ns in (0, 100 * MS, 130 * MS, 250 * MS):   # unstamped first, one between two ticks
        msg = ThrusterCommand(thrust=[t_ns * 1e-9, -1.5, 0.1, 1e-300])
        msg.header.stamp, msg.header.frame_id = stamp(t_ns), 'base_link'
        recorded.append(serialize(msg))
        writer.write('/rov/cmd/thrusters', t_ns, recorded[-1])
    writer.close()
    law = make(ReplayCommands, Shell(), bag=str(tmp_path / 'bag'), namespace='/rov')
    sent = [law.tick(t * 100 * MS, []) for t in range(4)]
    assert [len(s) for s in sent] == [1, 2, 1, 0]
    messages = [msg for s in sent for topic, msg in s if topic == 'cmd/thrusters']
    assert all(isinstance(msg, ThrusterCommand) for msg in messages)
    assert [serialize(msg) for msg in messages] == recorded


CONTROL_MATHS = [ThrustAllocator, StationKeepingLaw, DepthPitchLQR, VerticalOvershoot,
                 TrimController, HeadingAutopilot, FoilHeightLaw, manoeuvres.Manoeuvre]


@pytest.mark.parametrize('cls', CONTROL_MATHS, ids=lambda c: c.__name__)
def test_the_control_maths_of_every_law_is_update_t(cls):
    assert list(inspect.signature(cls.update).parameters)[:2] == ['self', 't']
