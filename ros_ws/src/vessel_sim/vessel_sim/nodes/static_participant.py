"""A lockstep participant that never ticks (period 0): the recorder, or the scenario runner
publishing its setpoints. It takes part in the start-up handshake of docs/lockstep.md so that
nothing it reads or publishes is lost at t = 0: it announces, on the `_lockstep` topic of each
namespace it joins, what it reads and what it has published in total, and whether all its
endpoints towards the participants it knows are matched. A reader (the recorder) announces how
far it has read: the coordinators' latest tick it has taken, every READER_REPORT_TICKS of their
ticks; a coordinator waits for it only when it falls too far behind, and at the last tick, which
the reader announces once it holds every message announced on its topics over the run, so the
run ends only when everything is recorded.
"""
from vessel_msgs.msg import LockstepAnnouncement

from ..lockstep import Announcement, Ledger
from ..lockstep.protocol import ALL_TOPICS, READER_REPORT_TICKS, new_instance
from ..lockstep.reader import held_to_the_end
from .common import LOCKSTEP_QOS, LOCKSTEP_TOPIC
from .lockstep_msg import from_msg, to_bytes


class StaticParticipant:
    def __init__(self, node, on_change=None, complete=lambda: True, reads_all=False):
        """`on_change()`: called when what it knows of the others changes (the recorder
        subscribes the new participants' outputs then); `complete()`: the owner's own condition
        for readiness (the recorder: every topic of the participants subscribed); `reads_all`:
        it reads whatever the participants publish (the recorder), so it is admitted only once
        it knows them all."""
        self.node = node
        self.name = node.get_fully_qualified_name()
        self.instance = new_instance()
        self.ledger = Ledger(self.name)
        self.on_change = on_change
        self.complete = complete
        self.reads_all = reads_all
        self.inputs = {}        # topic -> subscription
        self.outputs = {}       # topic -> [publisher, total published]
        self.namespaces = {}    # ns -> announcement publisher
        self.received = {}      # topic -> messages received (of the inputs)
        self.final_ns = -1      # the last tick, once announced as held
        self.progress_ns = -1   # a reader: the coordinators' latest tick taken, as announced
        self._final_pending = False     # a coordinator announced its last tick
        self._before_start = True       # no coordinator has announced a tick yet
        self._announced = None

    def join(self, ns):
        """Take part in the namespace `ns` ('/rov'): listen to and announce on its `_lockstep`."""
        if ns in self.namespaces:
            return
        topic = f'{ns.rstrip("/")}/{LOCKSTEP_TOPIC}'
        self.namespaces[ns] = self.node.create_publisher(LockstepAnnouncement, topic,
                                                         LOCKSTEP_QOS)
        self.node.create_subscription(LockstepAnnouncement, topic, self._on_announcement,
                                      LOCKSTEP_QOS)
        self._announced = None
        self.evaluate()

    def read(self, topic, subscription):
        self.inputs[topic] = subscription
        self.received.setdefault(topic, 0)

    def read_local(self, topic):
        """An input published in this process and handed over directly (no subscription to
        match)."""
        self.inputs.pop(topic, None)
        self.received.setdefault(topic, 0)

    def on_message(self, topic):
        """A message of input `topic` arrived."""
        self.received[topic] += 1
        if self._before_start:
            self.evaluate()             # it may hold the latched messages announced now
        elif self._final_pending:
            self._try_final()

    def published(self, topic, publisher, count=1):
        entry = self.outputs.setdefault(topic, [publisher, 0])
        entry[1] += count

    def _on_announcement(self, msg):
        if msg.source == self.name:
            return
        a = from_msg(msg)
        if self.ledger.update(a):
            if self.on_change is not None:
                self.on_change()
            self.evaluate()
        if a.stamp_ns >= 0:
            self.ledger.prune(a.stamp_ns)       # only the totals are needed here
            self._before_start &= not a.coordinator
        if a.coordinator and a.final and self.received and self.final_ns < 0:
            self._final_pending = True
        elif a.coordinator and self.received and self.final_ns < 0 and \
                a.stamp_ns >= self.progress_ns + READER_REPORT_TICKS * a.period_ns:
            self._report_progress()
        if self._final_pending:
            self._try_final()

    def _report_progress(self):
        """Announce how far it has read: the tick every coordinator has reached (the
        announcements are taken in the order they arrived, with the samples they count)."""
        t = min(a.stamp_ns for a in self.ledger.latest.values() if a.coordinator)
        if t > self.progress_ns:
            self.progress_ns = t
            self._announce_stamp()

    def _try_final(self):
        """Announce the last tick once everything announced over the run is held."""
        t = held_to_the_end(self.ledger, self.received)
        if t is None:
            return
        self._final_pending = False
        self.final_ns = t
        self._announce_stamp()

    def known_outputs(self):
        """Topics published by the participants known."""
        return sorted({t for a in self.ledger.latest.values() for t in a.outputs})

    def ready(self):
        for topic, sub in self.inputs.items():
            if sub.get_publisher_count() < len(self.ledger.producers(topic)):
                return False
        for a in self.ledger.latest.values():     # what a coordinator published before t = 0
            if a.coordinator and a.stamp_ns < 0:
                if any(self.received.get(t, n) < n for t, n in zip(a.outputs, a.counts)):
                    return False
        for topic, (pub, _) in self.outputs.items():
            if pub.get_subscription_count() < len(self.ledger.readers(topic)):
                return False
        return bool(self.complete())

    def evaluate(self, _info=None):
        """Announce again (in every namespace) when readiness or what we know changed (also a
        matched-event callback)."""
        state = (self.ready(), tuple(sorted(self.ledger.latest)), tuple(sorted(self.received)),
                 tuple((t, n) for t, (_, n) in sorted(self.outputs.items())))
        if state != self._announced:
            self._announced = state
            self._publish()

    def _announce_stamp(self):
        """Announce a new progress or last tick with what was last announced (readiness is not
        evaluated again for it: that walks every input, and progress comes every few ticks)."""
        if self._announced is None:
            self.evaluate()
        else:
            self._publish()

    def _publish(self):
        ready, peers, inputs, outputs = self._announced
        if self.reads_all:
            inputs = (ALL_TOPICS,) + inputs
        msg = to_bytes(Announcement(
            source=self.name, instance=self.instance, period_ns=0, inputs=inputs,
            outputs=tuple(t for t, _ in outputs), peers=peers, ready=ready,
            stamp_ns=self.final_ns if self.final_ns >= 0 else self.progress_ns,
            counts=tuple(n for _, n in outputs),
            final=self.final_ns >= 0))
        for pub in self.namespaces.values():
            pub.publish(msg)
