"""Plant node: integrates one vessel model and publishes its state and emulated sensors.

    ros2 run vessel_sim plant --ros-args -r __ns:=/rov -p vessel:=rov -p mode:=lockstep \
        -p lockstep_topics:=cmd/thrusters -p lockstep_period:=0.1 -p initial.down:=5.0

Parameters (validated at start; a bad one ends the node with one line naming it):
  vessel            rov | submarine | ship | hydrofoil
  params_file       vessel parameter YAML (default: share/vessel_sim/params/<vessel>.yaml)
  model.*, sensors.*, initial.*, environment.*   dotted overrides of the parameter file; a
                    string value starting with '[' or '{' is YAML text, e.g.
                    -p sensors.dvl.faults:="'[{kind: freeze, start: 10.0, end: 20.0}]'"
  environment       YAML text of the environment section (current, wind, waves, seabed, walls)
  seed              noise and environment seed (int >= 0)
  dt                integration step [s] (0: the model's default)
  mode              lockstep | realtime;  rate: realtime factor (2.0 = twice as fast)
  duration          stop after this much sim time [s] (0: run until shut down)
  state_rate        rate of odom/state/actuators [Hz]
  lockstep_topics   comma-separated command topics to wait for, e.g. "cmd/thrusters"
  lockstep_period   [s] sim time between waits (the controllers' period)
  lockstep_timeout  [s] wall time to wait before reporting and going on; a topic that timed out
                    is not waited for again until a command on it arrives (a dead controller
                    does not stall the run)
  command_timeout   [s] sim time after the last valid command received on a topic before it is
                    reported stale on /diagnostics and the topic's fields take the model's
                    `safe_command` (0: never); the next command received ends it
  wait_for_node     name of a node (e.g. the recorder) that must subscribe to every output
                    before the first step (waits up to `startup_timeout` s)
"""
import bisect
import math
import os
import time

import numpy as np
import rclpy
import yaml
from diagnostic_msgs.msg import DiagnosticStatus
from nav_msgs.msg import Odometry
from rclpy.duration import Duration
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy, HistoryPolicy
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Range
from vessel_msgs.msg import (ActuatorState, BallastCommand, ControlSurfaces, FoilFlaps,
                             PropulsionCommand, ThrusterCommand, VesselState)

from ..commands import CommandRejected, check_command
from ..config import set_dotted
from ..models import MODELS
from ..models.base import ParameterError
from ..simulation import Simulation
from . import ros_convert
from .common import CLOCK_QOS, NUDGE_AFTER, RELIABLE, Diagnostics, declare_checked, \
    fill_message, run_node, stopped_by_signal

STEADY_GRAPH = 1.0   # [s] wall: a lockstep start waits until the graph is this long unchanged
COMMAND_QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                         history=HistoryPolicy.KEEP_LAST)


def _propulsion_fields(m):
    if m.mode == PropulsionCommand.SHAFT_SPEED:
        return {'shaft_speed': m.shaft_speed}
    if m.mode == PropulsionCommand.ENGINE_ORDER:
        return {'engine_order': m.engine_order}
    if m.mode == PropulsionCommand.SPEED:
        return {'speed': m.speed}
    raise CommandRejected(f'unknown propulsion mode {m.mode}')


# command topic -> (message type, field names it can set, message -> {field: value})
COMMAND_TOPICS = {
    'cmd/control_surfaces': (ControlSurfaces, ('rudder', 'stern_planes', 'fairwater_planes'),
                             lambda m: {'rudder': m.rudder, 'stern_planes': m.stern_planes,
                                        'fairwater_planes': m.fairwater_planes}),
    'cmd/ballast': (BallastCommand, ('pump_lineup', 'pump_rate'),
                    lambda m: {'pump_lineup': m.lineup, 'pump_rate': m.rate_fraction}),
    'cmd/foils': (FoilFlaps, ('flap_forward', 'flap_aft_mid', 'flap_aft_port',
                              'flap_aft_starboard'),
                  lambda m: {'flap_forward': m.forward, 'flap_aft_mid': m.aft_mid,
                             'flap_aft_port': m.aft_port, 'flap_aft_starboard': m.aft_starboard}),
    'cmd/thrusters': (ThrusterCommand, ('thrusters',), lambda m: {'thrusters': list(m.thrust)}),
    'cmd/propulsion': (PropulsionCommand, ('shaft_speed', 'engine_order', 'speed'),
                       _propulsion_fields),
}


_ACTUATOR_FIELDS = ActuatorState.get_fields_and_field_types()
_SEQUENCE_CASTS = {'sequence<double>': float, 'sequence<string>': str, 'sequence<boolean>': bool}


def _stamp_ns(stamp):
    return stamp.sec * 1_000_000_000 + stamp.nanosec


def _order(item):
    return item[0], item[1]


def _text(v):
    v = np.atleast_1d(v)
    return f'{v[0]:g}' if v.size == 1 else '[' + ', '.join(f'{x:g}' for x in v) + ']'


def _yaml_text(name, value):
    """Override values that ROS parameters cannot carry (lists of mappings, e.g. fault
    windows) come as YAML text."""
    if isinstance(value, str) and value.lstrip()[:1] in ('[', '{'):
        try:
            return yaml.safe_load(value)
        except yaml.YAMLError as e:
            raise ParameterError(name, value, f'YAML text ({e})')
    return value


class Plant(Node):
    def __init__(self):
        super().__init__('plant', automatically_declare_parameters_from_overrides=True)
        vessel = declare_checked(self, 'vessel', 'rov', choices=sorted(MODELS))
        self.vessel = vessel
        params_file = declare_checked(self, 'params_file', '')
        seed = declare_checked(self, 'seed', 0, low=0, high=2**31 - 1)
        dt = declare_checked(self, 'dt', 0.0, low=0.0, high=1.0)
        self.mode = declare_checked(self, 'mode', 'lockstep', choices=['lockstep', 'realtime'])
        self.rate = declare_checked(self, 'rate', 1.0, low=0.0, high=1000.0, low_open=True)
        self.duration = declare_checked(self, 'duration', 0.0, low=0.0)
        state_rate = declare_checked(self, 'state_rate', 50.0, low=0.0, high=10000.0,
                                     low_open=True)
        topics = declare_checked(self, 'lockstep_topics', '')
        lockstep_period = declare_checked(self, 'lockstep_period', 0.1, low=0.0, low_open=True)
        self.lockstep_timeout = declare_checked(self, 'lockstep_timeout', 5.0, low=0.0,
                                                low_open=True)
        command_timeout = declare_checked(self, 'command_timeout', 1.0, low=0.0)
        self.command_timeout_ns = int(round(command_timeout * 1e9))
        self.wait_for_node = declare_checked(self, 'wait_for_node', '')
        self.startup_timeout = declare_checked(self, 'startup_timeout', 30.0, low=0.0)
        env_text = declare_checked(self, 'environment', '')
        timeline_text = declare_checked(self, 'command_timeline', '')

        overrides = {}
        for prefix in ('model', 'sensors'):
            for name, p in self.get_parameters_by_prefix(prefix).items():
                overrides[f'{prefix}.{name}'] = _yaml_text(f'{prefix}.{name}', p.value)
        initial = {n: p.value for n, p in self.get_parameters_by_prefix('initial').items()}
        try:
            environment = yaml.safe_load(env_text) if env_text else {}
        except yaml.YAMLError as e:
            raise ParameterError('environment', env_text, f'YAML text ({e})')
        for name, p in self.get_parameters_by_prefix('environment').items():
            set_dotted(environment, name, p.value)
        try:
            self.sim = Simulation.from_config(vessel, seed=seed, overrides=overrides,
                                              initial=initial, environment=environment,
                                              dt=dt or None, params_file=params_file or None)
        except (FileNotFoundError, ValueError, yaml.YAMLError) as e:
            if isinstance(e, ParameterError):
                raise
            text = ' '.join(str(e).split())       # a YAML error spans several lines
            raise ParameterError('params_file', params_file or vessel, f'a readable file ({text})')
        sim = self.sim
        self.state_every = self._every('state_rate', 1.0 / state_rate)
        self.lockstep_every = self._every('lockstep_period', lockstep_period)
        self.lockstep_topics = [t.strip() for t in topics.split(',') if t.strip()]

        self.diag = Diagnostics(self, hardware_id=f'{vessel}_plant')
        self.clock_pub = self.create_publisher(Clock, '/clock', CLOCK_QOS)
        self.odom_pub = self.create_publisher(Odometry, 'odom', RELIABLE)
        self.state_pub = self.create_publisher(VesselState, 'state', RELIABLE)
        self.act_pub = self.create_publisher(ActuatorState, 'actuators', RELIABLE)
        self.sensor_pubs = {}
        self._faulted = {}         # sensor name -> fault kind in force
        for name, sensor in sim.sensors.items():
            msg_type = ros_convert.MESSAGE_TYPES[sensor.type]
            self.sensor_pubs[name] = (self.create_publisher(msg_type, sensor.topic, RELIABLE),
                                      sensor.frame_id)
            alt_topic = getattr(sensor, 'altitude_topic', None)
            if alt_topic:
                self.sensor_pubs[name + '/altitude'] = (
                    self.create_publisher(Range, alt_topic, RELIABLE), sensor.frame_id)

        fields = sim.model.command_fields
        self.pending = {}          # topic -> [(stamp_ns, seq, values)]
        self.latest_stamp = {}     # topic -> newest stamp received (lockstep bookkeeping)
        self.applied_stamp = {}
        self.heard_stamp = {}      # topic -> sim time of the last accepted command over ROS
        self.stale = set()         # topics whose commands timed out (safe command in force)
        self.absent = set()        # lockstep topics not waited for since a lockstep timeout
        self._nudge = True         # until the first lockstep round completes (start-up losses)
        self._seq = 0
        self.command_subs = {}
        for topic, (msg_type, names, extract) in COMMAND_TOPICS.items():
            if any(n in fields for n in names):
                self.command_subs[topic] = self.create_subscription(
                    msg_type, topic,
                    lambda m, tp=topic, ex=extract: self._on_command(tp, m, ex, live=True),
                    COMMAND_QOS)
                self.pending[topic] = []
        self._load_timeline(timeline_text)
        for topic in self.lockstep_topics:
            if topic not in self.pending:
                raise ParameterError('lockstep_topics', topic,
                                     'command topics of this vessel: ' + ', '.join(self.pending))
        # Between lockstep waits the executor is only polled when a command may arrive there:
        # a topic nobody waits for, or a lockstep topic whose controller went quiet.
        self.free_topics = [t for t in self.pending if t not in self.lockstep_topics]
        self.get_logger().info(
            f'{vessel}: dt {sim.dt:g} s, {len(sim.sensors)} sensors, mode {self.mode}'
            + (f', lockstep on {self.lockstep_topics}' if self.lockstep_topics else ''))

    def _every(self, name, period):
        every = period / self.sim.dt
        if every < 1.0 - 1e-9 or abs(every - round(every)) > 1e-6:
            raise ParameterError(name, period, f'a period that is a multiple of dt = '
                                               f'{self.sim.dt:g} s')
        return int(round(every))

    # ---- commands -------------------------------------------------------------------------
    def _load_timeline(self, text):
        """Open-loop commands [{t, topic, fields}] applied from their time t (scenario files)."""
        try:
            items = yaml.safe_load(text) if text else []
        except yaml.YAMLError as e:
            raise ParameterError('command_timeline', text, f'YAML text ({e})')
        for i, item in enumerate(items or []):
            topic = item.get('topic') if isinstance(item, dict) else None
            if topic not in self.pending:
                raise ParameterError(f'command_timeline.{i}.topic', topic,
                                     'one of ' + ', '.join(self.pending))
            msg_type, _, extract = COMMAND_TOPICS[topic]
            msg = fill_message(msg_type(), item.get('fields') or {},
                               f'command_timeline.{i}.fields.')
            t = item.get('t', 0.0)
            if not isinstance(t, (int, float)) or not t >= 0.0:
                raise ParameterError(f'command_timeline.{i}.t', t, '>= 0')
            msg.header.stamp = ros_convert.time_msg(int(round(t * 1e9)))
            self._on_command(topic, msg, extract)

    def _on_command(self, topic, msg, extract, live=False):
        fields = self.sim.model.command_fields
        try:
            values = {k: v for k, v in extract(msg).items() if k in fields}
            stamp = _stamp_ns(msg.header.stamp) or self.sim.t_ns   # unstamped: apply now
            if stamp < self.applied_stamp.get(topic, -1):
                raise CommandRejected(f'stamp {stamp * 1e-9:.3f} s is older than the command '
                                      f'in force ({self.applied_stamp[topic] * 1e-9:.3f} s)')
            accepted, notes = check_command(fields, values)
        except CommandRejected as e:
            self.diag.report(f'rejected {topic}', str(e), DiagnosticStatus.ERROR,
                             stamp=ros_convert.time_msg(self.sim.t_ns))
            self.latest_stamp[topic] = max(self.latest_stamp.get(topic, -1),
                                           _stamp_ns(msg.header.stamp))
            return
        for note in notes:
            self.diag.report(f'clamped {topic}', note, stamp=ros_convert.time_msg(self.sim.t_ns))
        self._seq += 1
        bisect.insort(self.pending[topic], (stamp, self._seq, accepted), key=_order)
        self.latest_stamp[topic] = max(self.latest_stamp.get(topic, -1), stamp)
        if live:
            self.heard_stamp[topic] = self.sim.t_ns     # arrival, not stamp: no stamp fools it
            self.absent.discard(topic)

    def _apply_due_commands(self):
        t_ns = self.sim.t_ns
        for topic, queue in self.pending.items():
            if not queue or queue[0][0] > t_ns:
                continue
            while queue and queue[0][0] <= t_ns:
                stamp, _, values = queue.pop(0)
                self.sim.cmd.update(values)
                self.applied_stamp[topic] = stamp
            if topic in self.stale:
                self.stale.discard(topic)
                self.diag.clear(f'stale {topic}')
                self.get_logger().info(f'{topic}: commands resumed at t = {t_ns * 1e-9:.3f} s')
        if self.command_timeout_ns:
            self._check_stale(t_ns)

    def _check_stale(self, t_ns):
        """Topics silent for longer than command_timeout get the model's safe command."""
        for topic, heard in self.heard_stamp.items():
            if topic in self.stale or t_ns - heard <= self.command_timeout_ns:
                continue
            self.stale.add(topic)
            names = COMMAND_TOPICS[topic][1]
            safe = {k: np.array(v, dtype=float) for k, v in
                    self.sim.model.safe_command(self.sim.cmd).items() if k in names}
            self.sim.cmd.update(safe)
            values = ', '.join(f'{k} = {_text(v)}' for k, v in safe.items())
            self.diag.report(f'stale {topic}', f'no command for {t_ns * 1e-9 - heard * 1e-9:.2f} s '
                             f'(command_timeout); safe command {values} until commands resume',
                             DiagnosticStatus.WARN, ros_convert.time_msg(t_ns))

    # ---- outputs --------------------------------------------------------------------------
    def _publish_outputs(self):
        sim = self.sim
        stamp = ros_convert.time_msg(sim.t_ns)
        names = sim.due_sensors()
        state_due = sim.k % self.state_every == 0
        if names or state_due:
            truth = sim.truth()
        for name in names:
            sensor = sim.sensors[name]
            meas = sensor.sample(truth, sim.env)
            if sensor.status.startswith('fault:'):
                self._report_fault(name, sensor.status[6:], stamp)
            elif self._faulted.pop(name, None):
                self.diag.clear(f'{name} fault')
            if meas is None:
                if sensor.status == 'dropout':
                    self.diag.report(f'{name} dropout', 'sample lost', DiagnosticStatus.OK, stamp)
                continue
            pub, frame = self.sensor_pubs[name]
            if hasattr(meas, 'bottom_lock'):
                self._publish_velocity(name, pub, frame, stamp, meas)
                continue
            pub.publish(ros_convert.CONVERTERS[type(meas)][1](stamp, frame, meas))
        if state_due:
            x = sim.x
            self.odom_pub.publish(ros_convert.odometry(stamp, x))
            self.state_pub.publish(ros_convert.vessel_state(stamp, self.vessel, truth,
                                                            truth.water_velocity, x))
            self.act_pub.publish(self._actuator_msg(stamp))
            for level, name, message in sim.model.events(sim.t, x, sim.env):
                self.diag.report(name, message, level, stamp)
        self.diag.maybe_publish(sim.t, stamp)
        self.clock_pub.publish(Clock(clock=stamp))

    def _report_fault(self, name, kind, stamp):
        """An injected fault window (sensors.<name>.faults) in force: one WARN per sample."""
        self._faulted[name] = kind
        what = 'no samples' if kind == 'dropout' else 'the last sample repeated'
        self.diag.report(f'{name} fault', f'injected {kind}: {what}', DiagnosticStatus.WARN, stamp)

    def _publish_velocity(self, name, pub, frame, stamp, meas):
        if meas.bottom_lock:
            pub.publish(ros_convert.dvl_twist(stamp, frame, meas))
            self.diag.clear(f'{name} no bottom lock')
        else:
            self.diag.report(f'{name} no bottom lock', f'altitude {meas.altitude:.1f} m outside '
                             'the bottom-track range', DiagnosticStatus.WARN, stamp)
        alt = self.sensor_pubs.get(name + '/altitude')
        if alt is not None:
            sensor = self.sim.sensors[name]
            alt[0].publish(ros_convert.range_msg(stamp, frame, sensor.altitude_range(meas)))

    def _actuator_msg(self, stamp):
        msg = ActuatorState()
        msg.header.stamp = stamp
        for key, value in self.sim.model.actuator_state(self.sim.x, self.sim.cmd).items():
            kind = _ACTUATOR_FIELDS[key]
            if key in ('surfaces', 'flaps'):
                sub = getattr(msg, key)
                for k, v in value.items():
                    setattr(sub, k, float(v))
            elif kind.startswith('sequence<'):
                cast = _SEQUENCE_CASTS[kind]
                setattr(msg, key, [cast(v) for v in value])
            else:
                setattr(msg, key, int(value) if kind.startswith('uint') else float(value))
        return msg

    # ---- stepping -------------------------------------------------------------------------
    def spin(self):
        executor = SingleThreadedExecutor()
        executor.add_node(self)
        self._wait_for_graph(executor)
        wall0 = time.monotonic()
        end_k = math.inf if self.duration <= 0 else int(round(self.duration / self.sim.dt))
        while rclpy.ok() and self.sim.k <= end_k:
            self._publish_outputs()
            if self.sim.k == end_k:
                break
            if self.mode == 'lockstep':
                if self.lockstep_topics and self.sim.k % self.lockstep_every == 0:
                    self._wait_for_commands(executor)
                elif self.free_topics or self.absent or not self.lockstep_topics:
                    self._drain(executor)
            else:
                target = wall0 + (self.sim.k + 1) * self.sim.dt / self.rate
                self._drain(executor)
                while rclpy.ok() and (remaining := target - time.monotonic()) > 0:
                    executor.spin_once(timeout_sec=remaining)
            self._apply_due_commands()
            self.sim.step()
        if stopped_by_signal():      # the context is gone: nothing more can be sent
            return
        self.diag.publish(ros_convert.time_msg(self.sim.t_ns))
        wall = time.monotonic() - wall0
        # Before exiting, let reliable readers (the recorder) acknowledge the last samples:
        # a process that ends at once can take its final messages with it.
        for pub in [self.clock_pub, self.odom_pub, self.state_pub, self.act_pub, self.diag.pub] \
                + [p for p, _ in self.sensor_pubs.values()]:
            pub.wait_for_all_acked(Duration(seconds=2.0))
        if wall > 0:
            self.get_logger().info(f'done: {self.sim.t:.2f} s simulated in {wall:.2f} s wall '
                                   f'(real-time factor {self.sim.t / wall:.1f})')

    def _drain(self, executor):
        executor.spin_once(timeout_sec=0.0)

    def _wait_for_commands(self, executor):
        t_ns = self.sim.t_ns
        deadline = time.monotonic() + self.lockstep_timeout
        nudge = time.monotonic() + NUDGE_AFTER
        while rclpy.ok():
            missing = [tp for tp in self.lockstep_topics
                       if tp not in self.absent and self.latest_stamp.get(tp, -1) < t_ns]
            if not missing:
                self._nudge = False
                return
            now = time.monotonic()
            if now >= deadline:
                self.absent.update(missing)
                self._nudge = True
                self.diag.report('lockstep timeout', f'no {", ".join(missing)} for t = '
                                 f'{t_ns * 1e-9:.3f} s within {self.lockstep_timeout:g} s; '
                                 'going on without waiting for it until it is heard again',
                                 DiagnosticStatus.WARN, ros_convert.time_msg(t_ns))
                return
            # Only before the first completed round or after a timeout may a tick have been
            # lost (endpoints still matching): ask again. A nudge during normal running would
            # put a timing-dependent duplicate /clock in the bag.
            if self._nudge and now >= nudge:
                self.clock_pub.publish(Clock(clock=ros_convert.time_msg(t_ns)))
                nudge = now + NUDGE_AFTER
            executor.spin_once(timeout_sec=0.01)

    def _wait_for_graph(self, executor):
        strict = bool(self.lockstep_topics or self.wait_for_node)
        pubs = [self.clock_pub, self.odom_pub, self.state_pub, self.act_pub,
                self.diag.pub] + [p for p, _ in self.sensor_pubs.values()]
        deadline = time.monotonic() + self.startup_timeout
        graph, steady_since, waiting = None, time.monotonic(), []
        while rclpy.ok() and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
            known = [self.count_subscribers(p.topic_name) for p in pubs]
            # a lockstep command publisher must be known, and matched to our subscription
            waiting = [tp for tp in self.lockstep_topics if not
                       0 < self.count_publishers(tp) <= self.command_subs[tp].get_publisher_count()]
            if self.wait_for_node:
                waiting += [p.topic_name for p in pubs if not any(
                    i.node_name == self.wait_for_node
                    for i in self.get_subscriptions_info_by_topic(p.topic_name))]
            if strict:
                # every subscriber the graph knows must be matched before the first sample,
                # or a controller may miss the samples of t = 0 (and a lockstep run diverge)
                waiting += [p.topic_name for p, n in zip(pubs, known)
                            if p.get_subscription_count() < n]
            # A node's endpoints are not all discovered at once (a controller's dvl reader was
            # seen after its imu reader, and missed the t = 0 sample): start only once the
            # graph has stayed the same for STEADY_GRAPH with everything matched.
            if waiting or known != graph:
                graph, steady_since = known, time.monotonic()
            elif not strict or time.monotonic() - steady_since >= STEADY_GRAPH:
                return
        if rclpy.ok():
            self.get_logger().warning(f'starting without subscribers/publishers on {waiting}')


def main(args=None):
    # FastDDS: write each sample inside publish(), in program order. With the rmw's default
    # asynchronous writers a step's sample may reach a controller after the /clock published
    # behind it; the controller then takes its tick without that sample (rare, load-dependent,
    # and the run is no longer reproducible).
    os.environ.setdefault('RMW_FASTRTPS_PUBLICATION_MODE', 'SYNCHRONOUS')
    run_node(Plant, args=args, spin=lambda node: node.spin())
