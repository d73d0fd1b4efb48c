"""One vessel of a world, at the message level: its simulation, its command inbox and what it
publishes at each of its steps (no rclpy: the plant node and the library loop both drive it).

Topics, relative to the vessel's namespace: `odom`, `state`, `actuators`, `joint_states` (movable
surfaces) and `/tf` at the state rate, each sensor's topic at its rate, `/diagnostics`; once,
before the first step, `/tf_static` and `robot_description` (LATCHED: transient local); commands
on `cmd/*` (COMMAND_TOPICS). Parameters (`from_params`, the plant's ROS parameters): vessel,
params_file, seed, dt, state_rate, command_timeout, environment (YAML text), command_timeline
(YAML text), publish_tf, tf_child_frame, frame_prefix, and the dotted overrides model.*,
sensors.*, initial.*, environment.* (README "Plant"). Frames: description/tree.py.
"""
import hashlib

import numpy as np
import yaml
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from sensor_msgs.msg import JointState, Range
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage
from vessel_msgs.msg import (ActuatorState, BallastCommand, ControlSurfaces, FoilFlaps,
                             PropulsionCommand, ThrusterCommand, VesselState)

from ..commands import CommandRejected
from ..config import set_dotted
from ..description.tree import VesselFrames, check_frame
from ..description.urdf import robot_description
from .. import registry
from ..parameters import ParameterError, ParamReader
from ..simulation import Simulation
from . import convert
from .diagnostics import ERROR, OK, WARN, Diagnostics
from .inbox import CommandInbox
from .messages import Encoded

MAX_STATE_RATE = 50.0       # [Hz] default rate of odom/state/actuators, at most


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


def vessel_seed(seed, name):
    """The seed of a vessel's sensor noise: from the world's seed and the vessel's name, so two
    vessels of one world never share noise and adding one changes no other."""
    digest = hashlib.sha256(f'{int(seed)}/{name.strip("/")}'.encode()).digest()
    return int.from_bytes(digest[:4], 'little')


def yaml_text(name, value):
    """Values ROS parameters cannot carry (lists of mappings, e.g. fault windows) come as YAML
    text: a string starting with '[' or '{'."""
    if isinstance(value, str) and value.lstrip()[:1] in ('[', '{'):
        try:
            return yaml.safe_load(value)
        except yaml.YAMLError as e:
            raise ParameterError(name, value, f'YAML text ({" ".join(str(e).split())})')
    return value


def _text(v):
    v = np.atleast_1d(v)
    return f'{v[0]:g}' if v.size == 1 else '[' + ', '.join(f'{x:g}' for x in v) + ']'


def default_state_period(dt):
    """The shortest multiple of dt whose rate is at most MAX_STATE_RATE."""
    every = max(1, int(np.ceil(1.0 / (MAX_STATE_RATE * dt) - 1e-9)))
    return every * dt


class VesselPlant:
    def __init__(self, name, kind, sim, emit, log, state_every, command_timeout_ns=0,
                 frames=None):
        """`name`: the vessel's namespace ('/rov'); `emit(topic, out)`: publish an Encoded
        message (runtime/messages.py; topics relative to the namespace, or absolute);
        `log(level, text)`; `frames`: its VesselFrames (default: plain names, odom -> base_link
        broadcast)."""
        self.name, self.kind, self.sim = name, kind, sim
        self.emit = emit
        self.state_every = state_every
        self.frames = frames or VesselFrames(kind, sim.model.params, sim.sensors)
        self.diag = Diagnostics(f'{name.rstrip("/")}/plant', f'{kind}_plant',
                                lambda m: self.emit('/diagnostics', Encoded.of(m)), log)
        fields = sim.model.command_fields
        self.inbox = CommandInbox({t: names for t, (_, names, _) in COMMAND_TOPICS.items()
                                   if any(n in fields for n in names)}, fields,
                                  command_timeout_ns)
        self.topics = [('odom', Odometry), ('state', VesselState), ('actuators', ActuatorState)]
        if self.frames.movable:
            self.topics.append(('joint_states', JointState))
        if self.frames.publish_tf or self.frames.movable:
            self.topics.append(('/tf', TFMessage))
        self._sensor_topics = {}
        for sname, sensor in sim.sensors.items():
            self._sensor_topics[sname] = (sensor.topic, self.frames.sensor_frames[sname])
            self.topics.append((sensor.topic, convert.MESSAGE_TYPES[sensor.type]))
            alt = getattr(sensor, 'altitude_topic', None)
            if alt:
                self.topics.append((alt, Range))
        self.topics.append(('/diagnostics', DiagnosticArray))
        self.latched = {'/tf_static': TFMessage, 'robot_description': String}
        self.topics += list(self.latched.items())
        self._faulted = {}

    @classmethod
    def from_params(cls, p, name, emit, log, environment=None, world_seed=None, shared=False):
        """From a ParamReader of the plant's parameters (vessel_sim/nodes/common.py NodeParams
        for ROS, a ParamReader of a dict in the library loop). `environment` and `world_seed`:
        the world's, when the vessel is one in a world (else from the parameters); `shared`: the
        world has several vessels (their frames are prefixed with their names)."""
        kind = p.choice('vessel', registry.names(), 'rov')
        params_file = p.text('params_file', '')
        seed = p.integer('seed', 0, low=0, high=2 ** 31 - 1) if world_seed is None else world_seed
        dt = p.number('dt', 0.0, low=0.0, high=1.0)
        state_rate = p.optional_number('state_rate', low=0.0, high=10000.0, low_open=True)
        command_timeout = p.number('command_timeout', 1.0, low=0.0)
        publish_tf = p.flag('publish_tf', True)
        tf_child = p.text('tf_child_frame', 'base_link')
        prefix = p.text('frame_prefix', name.strip('/') + '/' if shared else '')
        if prefix and not (check_frame('frame_prefix', prefix).endswith('/') and prefix != '/'):
            raise ParameterError('frame_prefix', prefix, "'' or a name ending in /, e.g. rov2/")
        timeline = yaml_text('command_timeline', p.raw('command_timeline', []) or [])
        env = environment
        if env is None:
            env = yaml_text('environment', p.text('environment', '') or '{}') or {}
            if not isinstance(env, dict):
                raise ParameterError('environment', env, 'YAML text of a mapping')
            for key, value in p.by_prefix('environment').items():
                set_dotted(env, key, yaml_text(f'environment.{key}', value))
        overrides = {f'{prefix}.{k}': yaml_text(f'{prefix}.{k}', v)
                     for prefix in ('model', 'sensors') for k, v in p.by_prefix(prefix).items()}
        initial = p.by_prefix('initial')
        try:
            sim = Simulation.from_config(kind, seed=vessel_seed(seed, name), environment_seed=seed,
                                         overrides=overrides, initial=initial, environment=env,
                                         dt=dt or None, params_file=params_file or None)
        except (FileNotFoundError, ValueError, yaml.YAMLError) as e:
            if isinstance(e, ParameterError):
                raise
            raise ParameterError('params_file', params_file or kind,
                                 f'a readable file ({" ".join(str(e).split())})') from None
        period = default_state_period(sim.dt) if state_rate is None else 1.0 / state_rate
        frames = VesselFrames(kind, sim.model.params, sim.sensors, prefix, publish_tf, tf_child)
        plant = cls(name, kind, sim, emit, log, _every('state_rate', period, sim.dt),
                    int(round(command_timeout * 1e9)), frames)
        plant.load_timeline(timeline)
        return plant

    # -- commands --------------------------------------------------------------------------------
    def load_timeline(self, items):
        """Open-loop commands [{t, topic, fields}] applied from their time t (scenario files)."""
        if not isinstance(items, list):
            raise ParameterError('command_timeline', items, 'a list of {t, topic, fields}')
        for i, item in enumerate(items):
            entry = ParamReader(item, f'command_timeline.{i}')
            topic = entry.choice('topic', self.inbox.topics, None)
            msg_type = COMMAND_TOPICS[topic][0]
            named = item.get('type')
            if named is not None and convert.message_type(named) is not msg_type:
                raise ParameterError(f'command_timeline.{i}.type', named,
                                     f'the type of {topic}, {msg_type.__name__}')
            msg = convert.fill_message(msg_type(), item.get('fields') or {},
                                       f'command_timeline.{i}.fields.')
            t = entry.number('t', 0.0, low=0.0)
            msg.header.stamp = convert.time_msg(int(round(t * 1e9)))
            self.receive(topic, msg, live=False)

    def receive(self, topic, msg, live=True):
        """A command message on `topic` (relative): queued until its stamp; rejections and
        clamps are reported."""
        fields = self.sim.model.command_fields
        t_ns = self.sim.t_ns
        stamp = msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec
        try:
            values = {k: v for k, v in COMMAND_TOPICS[topic][2](msg).items() if k in fields}
            notes = self.inbox.receive(topic, stamp, values, t_ns, live)
        except CommandRejected as e:
            self.diag.report(f'rejected {topic}', str(e), ERROR, t_ns)
            return
        for note in notes:
            self.diag.report(f'clamped {topic}', note, WARN, t_ns)

    def apply_commands(self):
        t_ns = self.sim.t_ns
        for topic in self.inbox.apply_due(t_ns, self.sim.cmd):
            self.diag.clear(f'stale {topic}')
            self.diag.log(0, f'{topic}: commands resumed at t = {t_ns * 1e-9:.3f} s')
        for topic in self.inbox.newly_stale(t_ns):
            names = COMMAND_TOPICS[topic][1]
            safe = {k: np.array(v, dtype=float) for k, v in
                    self.sim.model.safe_command(self.sim.cmd).items() if k in names}
            self.sim.cmd.update(safe)
            silent = (t_ns - self.inbox.heard[topic]) * 1e-9
            values = ', '.join(f'{k} = {_text(v)}' for k, v in safe.items())
            self.diag.report(f'stale {topic}', f'no command for {silent:.2f} s (command_timeout);'
                             f' safe command {values} until commands resume', WARN, t_ns)

    # -- outputs ---------------------------------------------------------------------------------
    def publish_step(self):
        """Everything due at this step: sensor samples, the state at the state rate,
        conditions on /diagnostics."""
        sim, emit = self.sim, self.emit
        t_ns = sim.t_ns
        names = sim.due_sensors()
        state_due = sim.k % self.state_every == 0
        truth = sim.truth() if names or state_due else None
        for name, meas in sim.sample_sensors(names, truth):
            sensor = sim.sensors[name]
            if sensor.status.startswith('fault:'):
                kind = sensor.status[6:]
                self._faulted[name] = kind
                what = 'no samples' if kind == 'dropout' else 'the last sample repeated'
                self.diag.report(f'{name} fault', f'injected {kind}: {what}', WARN, t_ns)
            elif self._faulted.pop(name, None):
                self.diag.clear(f'{name} fault')
            if meas is None:
                if sensor.status == 'dropout':
                    self.diag.report(f'{name} dropout', 'sample lost', OK, t_ns)
                continue
            topic, frame = self._sensor_topics[name]
            if hasattr(meas, 'bottom_lock'):
                self._velocity(sensor, topic, frame, meas, t_ns)
                continue
            emit(topic, convert.CONVERTERS[type(meas)][1](t_ns, frame, meas))
        if state_due:
            x, tree = sim.x, self.frames
            actuators = sim.model.actuator_state(sim.t, x, sim.cmd, sim.env)
            emit('odom', convert.odometry(t_ns, x, tree.odom, tree.tf_child))
            emit('state', convert.vessel_state(t_ns, self.kind, truth, truth.water_velocity, x,
                                               tree.odom_ned))
            emit('actuators', convert.actuator_state(t_ns, actuators))
            joints = tree.joint_positions(actuators)
            if joints:
                emit('joint_states', convert.joint_state(t_ns, joints))
            moving = tree.dynamic_transforms(x, joints)
            if moving:
                emit('/tf', convert.transforms(t_ns, moving))
            for level, name, message in sim.model.events(sim.t, x, sim.env):
                self.diag.report(name, message, level, t_ns)
        self.diag.maybe_publish(t_ns)

    def _velocity(self, sensor, topic, frame, meas, t_ns):
        if meas.bottom_lock:
            self.emit(topic, convert.dvl_twist(t_ns, frame, meas))
            self.diag.clear(f'{sensor.name} no bottom lock')
        else:
            self.diag.report(f'{sensor.name} no bottom lock', f'altitude {meas.altitude:.1f} m '
                             'outside the bottom-track range', WARN, t_ns)
        alt = getattr(sensor, 'altitude_topic', None)
        if alt:
            self.emit(alt, convert.range_msg(t_ns, frame, sensor.altitude_range(meas)))

    def static_messages(self):
        """[(topic, Encoded)] published once, before the first step (latched): the static
        transforms, stamped 0, and the URDF."""
        tree = self.frames
        return [('/tf_static', convert.transforms(0, tree.static_transforms())),
                ('robot_description',
                 convert.text(robot_description(tree, self.name.strip('/') or self.kind)))]


def _every(name, period, dt):
    every = period / dt
    if every < 1.0 - 1e-9 or abs(every - round(every)) > 1e-6:
        raise ParameterError(name, round(1.0 / period, 9),
                             f'a rate whose period is a multiple of dt = {dt:g} s')
    return int(round(every))

