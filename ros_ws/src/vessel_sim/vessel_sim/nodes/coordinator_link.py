"""A coordinator's ROS side in one namespace (the plant for each vessel, the player re-driving a
node): its announcements on `_lockstep`, the count of what it published in each window, and
whether its own endpoints are matched to the participants it knows (docs/lockstep.md)."""
from vessel_msgs.msg import LockstepAnnouncement

from ..lockstep import Announcement, Coordinator
from ..lockstep.protocol import new_instance
from .common import LOCKSTEP_QOS, LOCKSTEP_TOPIC
from .lockstep_msg import from_msg, to_bytes


class CoordinatorLink:
    def __init__(self, node, outputs, inputs, period_ns, expected, held, namespace='',
                 reader_lag_ns=None):
        """`outputs`: {topic: publisher}, `inputs`: {topic: subscription} (fully qualified);
        `held(topic, lo, hi)`: inputs held stamped in (lo, hi]; `namespace`: where to announce
        ('' : the node's own); `reader_lag_ns`: see Coordinator."""
        self.outputs, self.inputs, self.held = outputs, inputs, held
        self.local_reads = set()    # outputs a reader in this process takes without DDS
        self.coordinator = Coordinator(node.get_fully_qualified_name(), new_instance(),
                                       list(inputs), list(outputs), period_ns, expected,
                                       reader_lag_ns)
        topic = f'{namespace.rstrip("/")}/{LOCKSTEP_TOPIC}' if namespace else LOCKSTEP_TOPIC
        self.pub = node.create_publisher(LockstepAnnouncement, topic, LOCKSTEP_QOS)
        node.create_subscription(LockstepAnnouncement, topic, self._on_announcement, LOCKSTEP_QOS)
        self.counts = dict.fromkeys(outputs, 0)          # since the last announced tick
        self.window_counts = dict.fromkeys(outputs, 0)   # of the last announced tick
        self.window_start, self.stamp, self.final = -1, -1, False
        self._announced = None

    def count(self, topic, n=1):
        self.counts[topic] += n

    def _on_announcement(self, msg):
        if msg.source != self.coordinator.name:
            self.coordinator.on_announcement(from_msg(msg))

    def ready(self):
        need = self.coordinator.required_matches()
        matched = {t: s.get_publisher_count() for t, s in self.inputs.items()}
        matched.update({t: p.get_subscription_count() + (t in self.local_reads)
                        for t, p in self.outputs.items()})
        return all(matched.get(t, 0) >= n for t, n in need.items())

    def evaluate(self):
        """Announce again when readiness or the participants known changed; returns ready."""
        state = (self.ready(), tuple(self.coordinator.peers()))
        if state != self._announced:
            self._announced = state
            self.announce()
        return state[0]

    def announce(self):
        c = self.coordinator
        ready, peers = self._announced or (False, ())
        counts = self._announced_counts()
        self.pub.publish(to_bytes(Announcement(
            source=c.name, instance=c.instance, coordinator=True, period_ns=c.period_ns,
            inputs=tuple(c.inputs), outputs=tuple(c.outputs), peers=peers, ready=ready,
            window_start_ns=self.window_start, stamp_ns=self.stamp,
            counts=tuple(counts[t] for t in c.outputs), final=self.final,
            roster=c.roster_entries())))

    def _announced_counts(self):
        """After a tick, what it published in that tick's window; before the first, what it has
        published so far (the latched descriptions, which a recorder holds before t = 0)."""
        return self.window_counts if self.stamp >= 0 else self.counts

    def tick(self, t_ns, final=False):
        """Admit who can be, then announce tick t_ns: what was published since the last one."""
        self.coordinator.admit(t_ns, self.ready())
        self.window_start, self.stamp, self.final = self.stamp, t_ns, final
        self.window_counts, self.counts = self.counts, dict.fromkeys(self.counts, 0)
        self.announce()

    def waiting(self, t_ns):
        """(late participants, short input topics) of tick t_ns."""
        return self.coordinator.waiting(t_ns, self.window_start, self.held, self.final)
