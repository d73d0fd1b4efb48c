"""Plant node: integrates one vessel, or a world of several, and publishes their states and
emulated sensors; it owns `/clock` and coordinates the lockstep barrier (docs/lockstep.md).

    ros2 run vessel_sim plant --ros-args -r __ns:=/rov -p vessel:=rov
    ros2 run vessel_sim plant --ros-args -p vessels:="[rov1, ship]" --params-file world.yaml

One vessel: the node's namespace is the vessel's. A world: `vessels` names them; each gets a
node `/<name>/plant` whose parameters (vessel, initial.*, model.* ...) come from the params file,
and this node (`/plant`) holds the world's (mode, duration, seed, environment, ...).

Parameters of a vessel (runtime/vessel.py): vessel, params_file, seed, dt, state_rate,
command_timeout, environment, command_timeline, publish_tf, tf_child_frame, frame_prefix,
model.*, sensors.*, initial.*, environment.*.
Parameters of the run:
  mode              lockstep | realtime;  rate: realtime factor (2.0 = twice as fast)
  duration          stop after this much simulated time [s] (0: run until shut down)
  participants      fully qualified names of the participants to wait for before t = 0
  lockstep_timeout  [s] wall time a tick waits for a participant before declaring it absent
                    (reported on /diagnostics; it is waited for again once heard)
  startup_timeout   [s] wall time to wait for the expected participants
  lockstep_topics   command topics of outside controllers that are not participants: at every
                    lockstep_period the plant waits for a command stamped at the tick
                    (compatibility mode, reported once on /diagnostics)
  lockstep_period   [s] of those waits, and of the polls for other commands
  record            host a recorder (nodes/recorder.py, its parameters in the params file's
                    /recorder section) that takes the plant's outputs without DDS
"""
import gc
import time

import rclpy
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock

from ..parameters import ParameterError
from ..runtime import convert
from ..runtime.bus import type_name
from ..runtime.diagnostics import WARN
from ..runtime.engine import Engine
from ..runtime.vessel import COMMAND_TOPICS, VesselPlant, yaml_text
from ..runtime.world import World
from .barrier import Barrier, Outside
from .common import CLOCK_QOS, LATCHED, RELIABLE, NodeParams, make_executor, ros_log, \
    run_node, stopped_by_signal
from .coordinator_link import CoordinatorLink

COMMAND_QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                         history=HistoryPolicy.KEEP_LAST)
PACE_SLEEP = 0.001      # [s] realtime: the end of each step's wait is a plain sleep


class VesselNode:
    """One vessel's ROS side: publishers, command subscriptions, and the coordinator of its
    namespace (the participants there announce to it)."""

    def __init__(self, node, vessel, grid_ns, expected, clock_pub=None, hold=False,
                 recorder=None):
        """`hold`: keep what the vessel publishes until `release()` (realtime pacing);
        `recorder`: a recorder in this process, handed the outputs directly (all but the
        /diagnostics that every node publishes, which it subscribes)."""
        self.node, self.vessel = node, vessel
        self.hold, self.held_out = hold, []
        self.pubs = {t: node.create_publisher(typ, t, LATCHED if t in vessel.latched else RELIABLE)
                     for t, typ in vessel.topics}
        self.subs = {topic: node.create_subscription(
            COMMAND_TOPICS[topic][0], topic, lambda m, t=topic: vessel.receive(t, m),
            COMMAND_QOS) for topic in vessel.inbox.topics}
        outputs = {p.topic_name: p for p in self.pubs.values()}
        if clock_pub:
            outputs['/clock'] = clock_pub
        self._relative = {s.topic_name: rel for rel, s in self.subs.items()}
        self.link = CoordinatorLink(node, outputs, {s.topic_name: s for s in self.subs.values()},
                                    grid_ns, expected, self.held)
        self.coordinator = self.link.coordinator
        self._names = {rel: p.topic_name for rel, p in self.pubs.items()}
        self._local = {}             # relative topic -> fully qualified, taken by the recorder
        if recorder is not None:
            for rel, typ in vessel.topics:
                name = self._names[rel]
                if name != '/diagnostics':
                    recorder.local_topic(name, type_name(typ), self.pubs[rel])
                    self._local[rel] = name
            self.link.local_reads = set(self._local.values())
        self.recorder = recorder
        vessel.emit = self.emit
        # latched, before the first /clock: the recorder holds them before t = 0 (announced)
        for topic, out in vessel.static_messages():
            self._publish(topic, out.data)
            self.link.count(self._names[topic])

    def emit(self, topic, out):
        if self.hold:
            self.held_out.append((topic, out.data))
        else:
            self._publish(topic, out.data)
        self.link.count(self._names[topic])

    def _publish(self, topic, data):
        self.pubs[topic].publish(data)
        if topic in self._local:
            self.recorder.write_local(self._local[topic], data)

    def release(self):
        for topic, data in self.held_out:
            self._publish(topic, data)
        self.held_out = []

    def held(self, topic, lo_ns, hi_ns):
        return self.vessel.inbox.held(self._relative[topic], lo_ns, hi_ns)


class Plant:
    def __init__(self):
        root = Node('plant', automatically_declare_parameters_from_overrides=True)
        self.root = root
        p = NodeParams(root)
        log = ros_log(root)
        names = [str(n) for n in (p.raw('vessels', []) or [])]
        self.mode = p.choice('mode', ['lockstep', 'realtime'], 'lockstep')
        self.rate = p.number('rate', 1.0, low=0.0, high=1000.0, low_open=True)
        self.duration = p.number('duration', 0.0, low=0.0)
        expected = [str(n) for n in (p.raw('participants', []) or [])]
        self.lockstep_timeout = p.number('lockstep_timeout', 5.0, low=0.0, low_open=True)
        self.startup_timeout = p.number('startup_timeout', 30.0, low=0.0)
        compat = [t.strip() for t in p.text('lockstep_topics', '').split(',') if t.strip()]
        period = p.number('lockstep_period', 0.1, low=0.0, low_open=True)
        record = p.flag('record', False)
        self.clock_pub = root.create_publisher(Clock, '/clock', CLOCK_QOS)
        self.nodes = []
        if not names:
            ns = root.get_namespace()
            plants = [(root, VesselPlant.from_params(p, ns, None, log))]
        else:
            seed = p.integer('seed', 0, low=0, high=2 ** 31 - 1)
            env = yaml_text('environment', p.text('environment', '') or '{}') or {}
            plants = []
            for name in names:
                node = Node('plant', namespace='/' + name.strip('/'),
                            automatically_declare_parameters_from_overrides=True)
                vp = NodeParams(node)
                plants.append((node, VesselPlant.from_params(vp, node.get_namespace(), None,
                                                             ros_log(node), environment=env,
                                                             world_seed=seed,
                                                             shared=len(names) > 1)))
                vp.finish()
        p.finish()
        self.recorder = None
        if record:          # its parameters: the params file's /recorder section
            from .recorder import Recorder
            self.recorder = Recorder()
            self.recorder.local_topic('/clock', type_name(Clock), self.clock_pub)
        self.executor = None            # spin()'s
        self.world = World([v for _, v in plants])
        grid = self.world.grid_ns
        self.period_every = max(1, int(round(period * 1e9 / grid)))
        for i, (node, vessel) in enumerate(plants):
            ns = node.get_namespace().rstrip('/')
            mine = [n for n in expected if n.startswith(ns + '/') or n.count('/') == 1]
            self.nodes.append(VesselNode(node, vessel, grid, mine,
                                         self.clock_pub if i == 0 else None,
                                         hold=self.mode == 'realtime', recorder=self.recorder))
        self.outside = self._outside(compat)
        self.barrier = Barrier([vn.link for vn in self.nodes], self.lockstep_timeout,
                               self._report, nudge=self._publish_clock)
        for node, vessel in plants:
            vessel.diag.log(0, f'{vessel.kind} {vessel.name}: dt {vessel.sim.dt:g} s, '
                            f'{len(vessel.sim.sensors)} sensors, mode {self.mode}')

    def _outside(self, topics):
        """The compatibility mode's outside command topics (lockstep_topics), or None."""
        if not topics:
            return None
        found = {}
        for topic in topics:
            hits = {vn.subs[rel].topic_name: (vn, rel) for vn in self.nodes for rel in vn.subs
                    if topic in (rel, vn.subs[rel].topic_name)}
            if not hits:
                raise ParameterError('lockstep_topics', topic, 'command topics of the vessels: ' +
                                     ', '.join(s.topic_name for vn in self.nodes
                                               for s in vn.subs.values()))
            found.update(hits)
        self._owner = {fq: vn for fq, (vn, _) in found.items()}

        def waived(fq):             # a participant publishes it: the barrier covers it
            c = self._owner[fq].coordinator
            return bool(c.ledger.producers(fq, c.roster))

        def first_wait(fq, t):
            self._owner[fq].vessel.diag.report(
                'compatibility lockstep', f'{fq}: no participant publishes it; waiting for a '
                'command stamped at each tick (not exact, see docs/lockstep.md)', WARN, t)
        return Outside({fq: (lambda vn=vn, rel=rel: vn.vessel.inbox.latest(rel))
                        for fq, (vn, rel) in found.items()}, waived, first_wait)

    def _report(self, where, text, t_ns):
        vn = self._owner[where] if isinstance(where, str) else \
            next(vn for vn in self.nodes if vn.link is where)
        vn.vessel.diag.report('lockstep timeout', text, WARN, t_ns)

    def _publish_clock(self, t_ns):
        data = convert.clock(t_ns).data
        self.clock_pub.publish(data)
        if self.recorder is not None:
            self.recorder.write_local('/clock', data)
            self.recorder.maybe_flush()

    # -- stepping --------------------------------------------------------------------------------
    def spin(self):
        executor = make_executor()
        for vn in self.nodes:
            executor.add_node(vn.node)
        if self.root not in [vn.node for vn in self.nodes]:
            executor.add_node(self.root)
        if self.recorder is not None:
            executor.add_node(self.recorder)
        self.executor = executor
        self.barrier.start(executor, self.startup_timeout, self.root.get_logger().warning)
        # What start-up built lives to the end: out of the collector's way, so that its full
        # collections stay short (a realtime step must not stall on one).
        gc.freeze()
        self.wall0 = time.monotonic()
        realtime = self.mode == 'realtime'
        Engine(self.world, self.duration, self._publish_clock, self._sync,
               self._pace if realtime else None, rclpy.ok).run()
        if stopped_by_signal():      # the context is gone: nothing more can be sent
            return
        wall = time.monotonic() - self.wall0
        if wall > 0:
            sim_t = self.world.t_ns * 1e-9
            self.root.get_logger().info(f'done: {sim_t:.2f} s simulated in {wall:.2f} s wall '
                                        f'(real-time factor {sim_t / wall:.1f})')

    def _sync(self, t, final):
        """Between the outputs of grid point t and its commands: announce t to the
        participants ticking there and, in lockstep (and at the end), wait for them."""
        lockstep = self.mode == 'lockstep'
        ticking = [vn for vn in self.nodes if vn.coordinator.announces_at(t) or final or
                   (lockstep and vn.coordinator.readers_behind(t))]
        compat_point = (t // self.world.grid_ns) % self.period_every == 0
        for vn in ticking:
            vn.link.tick(t, final)
        if lockstep or final:      # the last tick: until all is recorded
            outside = self.outside if compat_point else None
            if ticking or outside:
                self.barrier.wait(self.executor, t, [vn.link for vn in ticking], outside)
            elif compat_point:
                self.executor.spin_once(timeout_sec=0.0)

    def _pace(self, t):
        """Realtime: take commands until the wall time of t; the last millisecond in a plain
        sleep, which wakes closer to its deadline than the executor's wait. Then let what the
        vessels hold for t go."""
        due = self.wall0 + t * 1e-9 / self.rate
        while rclpy.ok():
            remaining = due - time.monotonic()
            if remaining <= 0.0:
                break
            if remaining <= PACE_SLEEP:
                time.sleep(remaining)
                break
            self.executor.spin_once(timeout_sec=remaining - PACE_SLEEP)
        for vn in self.nodes:
            vn.release()

    def close(self):
        """Finalise the bag of a recorder in this process."""
        if self.recorder is not None:
            self.recorder.close()

    def destroy_node(self):
        # the executor first, as the runner does: collected later with its nodes' callbacks
        # still registered, it aborts the process ('Destroying callback manager with callbacks
        # remaining', seen once in CI at run_node's collection)
        executor, self.executor = self.executor, None
        if executor is not None:
            executor.shutdown()
        if self.recorder is not None:
            self.recorder.destroy_node()
        for vn in self.nodes:
            if vn.node is not self.root:
                vn.node.destroy_node()
        self.root.destroy_node()


def main(args=None):
    from ..bag.writer import BagError
    run_node(Plant, args=args, spin=lambda plant: plant.spin(), errors={BagError: 1})
