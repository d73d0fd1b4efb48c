"""The one ROS shell of every computing participant (vessel_sim.runtime.law.Law): controllers and
the manoeuvre driver. It subscribes the law's inputs, publishes its outputs and speaks the
lockstep barrier (docs/lockstep.md) on `_lockstep`:

- it announces itself (its inputs, outputs, period, the participants it knows, and whether all
  its endpoints towards them are matched) and again whenever that changes;
- once the coordinator has admitted it, it computes each of its ticks as soon as it holds every
  message announced for it (vessel_sim.lockstep.Follower), publishes the law's outputs, then
  announces the tick with the count of messages per output.

With `lockstep:=false` it ticks on a timer of the node's clock instead (sim time with
use_sim_time, else wall time: a controller on a real vessel), taking what has arrived.
Parameters: the law's, `rate` [Hz], `lockstep` (default true).
"""
import bisect

from diagnostic_msgs.msg import DiagnosticArray
from rclpy.event_handler import PublisherEventCallbacks, SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos_overriding_options import QoSOverridingOptions
from vessel_msgs.msg import LockstepAnnouncement

from ..bag.stamps import cdr_stamp_ns
from ..lockstep import Announcement, Follower
from ..lockstep.protocol import new_instance
from ..runtime.cdr import serialize
from ..runtime.law import LawContext, stamp_ns
from .common import LATCHED, LOCKSTEP_QOS, LOCKSTEP_TOPIC, RELIABLE, NodeParams, \
    ros_log, run_node
from .lockstep_msg import from_msg, to_bytes


class Participant(Node):
    def __init__(self, law_class, name=None, namespace=None, use_sim_time=True, parameters=None):
        """`parameters`: {name: value} given in code (a participant hosted in a tool's process)."""
        overrides = [Parameter('use_sim_time', value=use_sim_time)] + \
            [Parameter(k, value=v) for k, v in (parameters or {}).items()]
        super().__init__(name or law_class.node_name, namespace=namespace,
                         automatically_declare_parameters_from_overrides=True,
                         parameter_overrides=overrides)
        params = NodeParams(self)
        self.fq_name = self.get_fully_qualified_name()
        self.diag_pub = self.create_publisher(
            DiagnosticArray, '/diagnostics', RELIABLE,
            event_callbacks=PublisherEventCallbacks(matched=self._on_matched))
        self.law = law_class(params, LawContext(self.fq_name, ros_log(self), self._diagnose))
        lockstep = params.flag('lockstep', True)
        params.finish()
        law = self.law
        qos_options = QoSOverridingOptions.with_default_policies()
        self.pubs = {}
        for port in law.outputs:
            self.pubs[port.topic] = self.create_publisher(
                port.type, port.topic, RELIABLE, qos_overriding_options=qos_options,
                event_callbacks=PublisherEventCallbacks(matched=self._on_matched))
        # announced with the law's outputs, so that the recorder knows how many to expect
        self.outputs = [pub.topic_name for pub in self.pubs.values()] + [self.diag_pub.topic_name]
        self._published = {topic: [] for topic in self.outputs}     # stamps not yet announced
        self.subs, self.inputs, self._port_topic = [], [], {}
        for port in law.inputs:
            topic = self.resolve_topic_name(port.topic)
            self.inputs.append(topic)
            self._port_topic[topic] = port.topic
            self.subs.append((topic, self.create_subscription(
                port.type, port.topic, lambda msg, t=topic: self._on_input(t, msg),
                LATCHED if port.schedule else RELIABLE, qos_overriding_options=qos_options,
                event_callbacks=SubscriptionEventCallbacks(matched=self._on_matched))))
        self.follower = Follower(self.fq_name, new_instance(), self.inputs, law.period_ns,
                                 [t for t, p in zip(self.inputs, law.inputs) if p.schedule])
        self._window = (-1, -1, ())            # (window start, stamp, counts) last announced
        self._announced = None
        if lockstep:
            self.lockstep_pub = self.create_publisher(LockstepAnnouncement, LOCKSTEP_TOPIC,
                                                      LOCKSTEP_QOS)
            self.create_subscription(LockstepAnnouncement, LOCKSTEP_TOPIC, self._on_announcement,
                                     LOCKSTEP_QOS)
            self._evaluate()
        else:
            self.lockstep_pub = None
            self._held = []
            self.create_timer(1.0 / law.rate, self._on_timer)

    # -- inputs ----------------------------------------------------------------------------------
    def _on_input(self, topic, msg):
        header = getattr(msg, 'header', None)
        t = stamp_ns(header.stamp) if header is not None else 0
        if self.lockstep_pub is None:
            self._held.append((t, topic, msg))
            return
        self.follower.on_message(topic, t, msg)
        self._advance()

    def _on_announcement(self, msg):
        if msg.source == self.fq_name:
            return
        if self.follower.on_announcement(from_msg(msg)):
            self._evaluate()
        self._advance()

    def _diagnose(self, msg):
        data = serialize(msg)
        self.diag_pub.publish(data)
        bisect.insort(self._published[self.diag_pub.topic_name], cdr_stamp_ns(data))

    def _on_matched(self, _info):
        if getattr(self, 'lockstep_pub', None) is not None:
            self._evaluate()

    # -- ticks -----------------------------------------------------------------------------------
    def _advance(self):
        while (tick := self.follower.next_tick()) is not None:
            t, lo, messages, final = tick
            self._publish(t, messages)
            self._window = (lo, t, self._counts(lo, t))
            self._announce()

    def _on_timer(self):
        t = self.get_clock().now().nanoseconds
        held, self._held = sorted(self._held, key=lambda m: m[0]), []
        self._publish(t, [(topic, msg) for _, topic, msg in held])

    def _publish(self, t, messages):
        """Compute tick t and publish its outputs."""
        inputs = [(self._port_topic[topic], msg) for topic, msg in messages]
        for topic, msg in self.law.tick(t, inputs):
            data = serialize(msg)
            pub = self.pubs[topic]
            pub.publish(data)
            bisect.insort(self._published[pub.topic_name], cdr_stamp_ns(data))
        self.law.diag.maybe_publish(t)

    def _counts(self, lo, t):
        """Per output, the messages published stamped in (lo, t] (some may have been published
        ahead of their window); older stamps are forgotten."""
        counts = []
        for topic in self.outputs:
            stamps = self._published[topic]
            counts.append(bisect.bisect_right(stamps, t) - bisect.bisect_right(stamps, lo))
            del stamps[:bisect.bisect_right(stamps, t)]
        return tuple(counts)

    # -- announcements ---------------------------------------------------------------------------
    def _ready(self):
        need = self.follower.required_matches(self.outputs)
        matched = {t: sub.get_publisher_count() for t, sub in self.subs}
        matched.update({pub.topic_name: pub.get_subscription_count()
                        for pub in [*self.pubs.values(), self.diag_pub]})
        return all(matched.get(t, 0) >= n for t, n in need.items())

    def _evaluate(self):
        """Announce again when what we know or our readiness changed."""
        state = (self._ready(), tuple(self.follower.peers()))
        if state != self._announced:
            self._announced = state
            self._announce()

    def _announce(self):
        lo, t, counts = self._window
        ready, peers = self._announced
        self.lockstep_pub.publish(to_bytes(Announcement(
            source=self.fq_name, instance=self.follower.instance, period_ns=self.law.period_ns,
            inputs=tuple(self.inputs), outputs=tuple(self.outputs), peers=peers, ready=ready,
            window_start_ns=lo, stamp_ns=t, counts=counts)))


def main_for(law_class):
    """Console-script entry point for a Law."""
    def main(args=None):
        run_node(lambda: Participant(law_class), args=args)
    return main
