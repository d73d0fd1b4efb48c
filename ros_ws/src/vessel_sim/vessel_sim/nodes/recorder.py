"""Recorder node: every (or the selected) topic of the graph into a rosbag2 MCAP bag directory.

    ros2 run vessel_sim recorder --ros-args -p output:=runs/x/bag [-p topics:="[/rov/odom]"]
        [-p regex:='^/rov/'] [-p all:=true] [-p types:="['/rov/odom=nav_msgs/msg/Odometry']"]
        [-p max_bag_size:=0] [-p max_bag_duration:=0.0] [-p compression:=zstd]
        [-p lockstep:=true -p lockstep_namespaces:="[/rov]"]

Subscriptions are generic and raw (serialized CDR goes straight to the file, nothing decoded).
Topics are discovered by polling the graph (`discovery_period`, wall time); `types` subscribes
listed topics at once, before any publisher exists, so a lockstep run loses nothing at start-up.
The subscription QoS follows the publishers (reliable only if all are, transient-local only if
all are), as rosbag2 does; their offered profiles go into the bag.
Log time = simulation time: the header stamp for types starting with a std_msgs/Header (read
from the CDR bytes), the first transform's for tf2_msgs/TFMessage, the Clock value for /clock,
else the latest /clock received (0 before it).
By default /rosout and /parameter_events are left out (wall-clock content, not deterministic).
With `lockstep`, the recorder takes part in the lockstep start-up handshake of the namespaces
given (docs/lockstep.md): the plant starts only once the recorder has subscribed, and is matched
to, every topic the participants publish, so a lockstep run is recorded from t = 0; and the run
ends only once the recorder has announced that it holds every message announced over it.
In the plant's process (the plant's `record` parameter, scripts/run), the recorder takes the
plant's own outputs as the bytes the plant publishes (`local_topic`, `write_local`), without a
DDS delivery, and subscribes only to what others publish (controllers, setpoints, and
/diagnostics, which every node publishes).
The bag logic (schemas, QoS YAML, metadata, chunk policy) is in vessel_sim.bag.
"""
import importlib
import re
import sys
import time

from rclpy.clock import Clock as RosClock, ClockType
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from ..bag.msgdefs import DefinitionNotFound, full_definition, stamp_reader
from ..bag.qos import from_rclpy
from ..bag.writer import CHUNK_SIZE, BagError, BagWriter
from ..parameters import ParameterError
from .common import LOCKSTEP_TOPIC, NodeParams, run_node
from .static_participant import StaticParticipant

DEFAULT_EXCLUDE = r'^/(rosout|parameter_events)$'
MIN_DEPTH = 1000      # subscription queue: no drops at IMU rates while the file is written
DRAIN = 200           # messages taken per callback beyond the first


def take(sub):
    """Next queued serialized message of a raw subscription, or None (rclpy 7 handle API, as
    its executor calls it)."""
    with sub.handle:
        info = sub.handle.take_message(sub.msg_type, True)
    return None if info is None else info[0]


def message_class(type_name):
    pkg, kind, name = type_name.split('/')
    return getattr(importlib.import_module(f'{pkg}.{kind}'), name)


class Recorder(Node):
    def __init__(self):
        super().__init__('recorder', automatically_declare_parameters_from_overrides=True,
                         parameter_overrides=[Parameter('use_sim_time', value=True)])
        p = NodeParams(self)
        output = p.text('output', 'bag')
        if not output:
            raise ParameterError('output', output, 'a directory path')
        self.topics = [str(t) for t in p.raw('topics', []) or []]
        self.record_all = p.flag('all', False)
        self.regex = self._regex(p, 'regex', '')
        self.exclude = self._regex(p, 'exclude', DEFAULT_EXCLUDE)
        types = [str(t) for t in p.raw('types', []) or []]
        period = p.number('discovery_period', 0.5, low=0.0, high=60.0, low_open=True)
        compression = p.choice('compression', ['zstd', 'lz4', 'none'], 'zstd')
        chunk_size = p.integer('chunk_size', CHUNK_SIZE, low=1024)
        chunk_period = p.number('chunk_period', 0.0, low=0.0)       # [s] sim time, 0: none
        flush_period = p.number('flush_period', 1.0, low=0.0, high=60.0, low_open=True)
        max_size = p.integer('max_bag_size', 0, low=0)
        max_duration = p.number('max_bag_duration', 0.0, low=0.0)
        lockstep = p.flag('lockstep', False)
        namespaces = [str(n) for n in p.raw('lockstep_namespaces', []) or []]
        p.finish()
        self.pre = pre = {}
        for item in types:
            name, sep, type_name = item.partition('=')
            if not sep or type_name.count('/') != 2:
                raise ParameterError('types', item, "'/topic=pkg/msg/Type' entries")
            pre[name] = type_name

        self.writer = BagWriter(output, compression=compression, chunk_size=chunk_size,
                                chunk_period=chunk_period, split_size=max_size,
                                split_duration=max_duration)
        self.failed = None
        self.clock_ns = 0
        self.subs = {}           # topic -> (subscription, type, qos key)
        self.local = {}          # topic -> stamp reader: published in this process
        self.skipped = set()
        self.participant = None
        if lockstep:
            self.participant = StaticParticipant(self, on_change=self.discover,
                                                 complete=self._all_subscribed, reads_all=True)
            for ns in namespaces:
                self.participant.join(ns)
        for name, type_name in pre.items():
            self._subscribe(name, type_name, None)
        steady = RosClock(clock_type=ClockType.STEADY_TIME)
        self.create_timer(period, self.discover, clock=steady)
        self.flush_period = flush_period
        self._flushed = time.monotonic()
        self.create_timer(flush_period, self._flush, clock=steady)
        # until the lockstep start-up handshake is done, look for the participants' topics often
        self._fast = self.create_timer(0.02, self.discover, clock=steady) if lockstep else None
        self.discover()
        self.get_logger().info(f'recording to {self.writer.dir}')

    def _flush(self):
        """The open chunk to disk at least every flush_period of wall time: a kill -9 loses no
        more than that, however fast or slow the run goes."""
        self._flushed = time.monotonic()
        if self.failed is None and not self.writer.closed:
            try:
                self.writer.flush()
            except BagError as err:
                self.failed = err
                raise

    def maybe_flush(self):
        """Flush if flush_period has passed (the plant hosting the recorder calls it as it
        steps: its executor runs the flush timer only while it waits)."""
        if time.monotonic() - self._flushed >= self.flush_period:
            self._flush()

    def _all_subscribed(self):
        return all(t in self.subs or t in self.local for t in self.participant.known_outputs()
                   if self.selected(t))

    # -- what the hosting process publishes ------------------------------------------------------
    def local_topic(self, name, type_name, publisher):
        """A topic published by this process (`publisher`), handed over by `write_local`
        instead of subscribed."""
        record = self.selected(name)
        if not record and name != '/clock':      # /clock: for the log time of headerless ones
            return False
        self.local[name] = (stamp_reader(type_name), record)
        old = self.subs.pop(name, None)
        if old is not None:
            self.destroy_subscription(old[0])
        if record:
            full_definition(type_name)
            self.writer.add_topic(name, type_name, [from_rclpy(publisher.qos_profile)])
            if self.participant is not None:
                self.participant.read_local(name)

    def write_local(self, name, data):
        read_stamp, record = self.local[name]
        self._record(name, read_stamp, data, record)

    def _lockstep_evaluate(self, _info=None):
        """Tell the participants whether every topic they publish is subscribed and matched."""
        if self.participant is None:
            return
        self.participant.evaluate()
        if self._fast is not None and self.participant.ready():
            self.destroy_timer(self._fast)
            self._fast = None

    @staticmethod
    def _regex(p, name, default):
        value = p.text(name, default)
        try:
            return re.compile(value) if value else None
        except re.error as err:
            raise ParameterError(name, value, f'a Python regular expression ({err})') from None

    def selected(self, name):
        if self.exclude is not None and self.exclude.search(name) and name not in self.topics:
            return False
        if self.record_all or (not self.topics and self.regex is None and not self.pre):
            return '/_' not in name          # all topics, hidden ones excepted
        if name in self.topics or name in self.pre:
            return True
        return bool(self.regex is not None and self.regex.search(name))

    def discover(self):
        for name, types in self.get_topic_names_and_types():
            if self.participant is not None and name.endswith('/' + LOCKSTEP_TOPIC):
                self.participant.join(name[:-len(LOCKSTEP_TOPIC) - 1] or '/')
                continue
            if not (self.selected(name) or name == '/clock') or not types or name in self.local:
                continue
            pubs = self.get_publishers_info_by_topic(name)
            if not pubs:
                continue
            offered = [p.qos_profile for p in pubs]
            qos = self._subscription_qos(offered)
            key = (qos.reliability, qos.durability)
            current = self.subs.get(name)
            if current is not None and (current[2] is None and self._compatible(offered)
                                        or current[2] == key):
                continue
            self._subscribe(name, types[0], qos)
        self._lockstep_evaluate()

    @staticmethod
    def _compatible(offered):
        """A pre-subscription (reliable, volatile) serves reliable, volatile publishers only (a
        latched sample may have been published before it matched)."""
        return all(q.reliability == ReliabilityPolicy.RELIABLE and
                   q.durability == DurabilityPolicy.VOLATILE for q in offered)

    @staticmethod
    def _subscription_qos(offered):
        reliable = all(q.reliability == ReliabilityPolicy.RELIABLE for q in offered)
        latched = all(q.durability == DurabilityPolicy.TRANSIENT_LOCAL for q in offered)
        depth = max([MIN_DEPTH] + [q.depth for q in offered])
        return QoSProfile(
            depth=depth, history=HistoryPolicy.KEEP_LAST,
            reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
            durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)

    def _subscribe(self, name, type_name, qos):
        """Subscribe raw to `name`; qos None = pre-subscription before any publisher."""
        record = self.selected(name)
        try:
            cls = message_class(type_name)
            read_stamp = stamp_reader(type_name)
            if record:
                full_definition(type_name)        # the schema must exist before we record
        except (ImportError, AttributeError, ValueError, DefinitionNotFound) as err:
            if (name, type_name) not in self.skipped:
                self.skipped.add((name, type_name))
                self.get_logger().warning(f'not recording {name} ({type_name}): {err}')
            return
        old = self.subs.pop(name, None)
        if old is not None:
            self.destroy_subscription(old[0])

        def on_message(data):
            handle(data)
            # Take what else is queued on this topic now: the executor's per-message cost
            # (wait set, task) otherwise caps the recorder at a few thousand messages/s.
            for _ in range(DRAIN):
                data = take(sub)
                if data is None:
                    break
                handle(data)

        def handle(data):
            self._record(name, read_stamp, data, record, type_name)

        sub_qos = qos or QoSProfile(depth=MIN_DEPTH, reliability=ReliabilityPolicy.RELIABLE,
                                    durability=DurabilityPolicy.VOLATILE,
                                    history=HistoryPolicy.KEEP_LAST)
        sub = self.create_subscription(
            cls, name, on_message, sub_qos, raw=True,
            event_callbacks=SubscriptionEventCallbacks(matched=self._lockstep_evaluate))
        key = None if qos is None else (qos.reliability, qos.durability)
        self.subs[name] = (sub, type_name, key)
        if self.participant is not None and record:
            self.participant.read(name, sub)
        if record:
            self.get_logger().info(f'recording {name} ({type_name})')

    def _record(self, name, read_stamp, data, record, type_name=None):
        """One message of `name`: its log time, into the bag (a subscribed topic's channel is
        registered on its first message, with the QoS offered by then), counted for the
        lockstep barrier."""
        if self.failed is not None:
            return
        t_ns = read_stamp(data) if read_stamp else None
        if name == '/clock' and t_ns is not None:
            self.clock_ns = t_ns
        if not record:
            return
        try:
            if name not in self.writer.by_name:
                offered = [from_rclpy(p.qos_profile)
                           for p in self.get_publishers_info_by_topic(name)]
                self.writer.add_topic(name, type_name, offered)
            self.writer.write(name, self.clock_ns if t_ns is None else t_ns, data)
        except BagError as err:
            self.failed = err
            raise
        if self.participant is not None:
            self.participant.on_message(name)

    def close(self):
        """Finalise the bag (chunks, summary, metadata.yaml). Not after a write failure."""
        if self.failed is None and not self.writer.closed:
            self.writer.close()
            print(f'recorder: bag written: {self.writer.dir}', file=sys.stderr)  # rclpy is down


def main(args=None):
    run_node(Recorder, args=args, errors={BagError: 1})


if __name__ == '__main__':
    main()
