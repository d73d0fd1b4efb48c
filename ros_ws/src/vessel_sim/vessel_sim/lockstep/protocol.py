"""What a lockstep participant announces (vessel_msgs/LockstepAnnouncement as plain data).

Every participant publishes its announcement on `_lockstep` in its namespace: once when it
starts (`stamp_ns` -1), again whenever what it knows changes, and after each of its ticks. Counts
are per output topic, of the messages with a header stamp in (window_start_ns, stamp_ns]; a
participant that never ticks (`period_ns` 0: a recorder, a setpoint publisher) counts what it
has published in total. Only the coordinator (the plant) fills `roster`.
"""
import os
from dataclasses import dataclass, field

# Among a participant's inputs: it reads whatever the others publish (the recorder). Admission
# then requires it to know every participant that publishes, and to be matched to them.
ALL_TOPICS = '*'

# A reader that never ticks (the recorder) announces, as its stamp, the coordinators' latest tick
# it has taken, at least every READER_REPORT_TICKS of their ticks; a coordinator waits for it
# once READER_LAG_TICKS of its ticks ahead. The lag bounds the reader's backlog per publisher
# (at most one sample per topic and tick) well below the graph's QoS history (1000).
READER_LAG_TICKS = 100
READER_REPORT_TICKS = 10


@dataclass(frozen=True)
class RosterEntry:
    name: str
    instance: int
    since_ns: int           # the first tick at which the coordinator waits for it


@dataclass
class Announcement:
    source: str
    instance: int
    coordinator: bool = False
    period_ns: int = 0
    inputs: tuple = ()
    outputs: tuple = ()
    peers: tuple = ()
    ready: bool = False
    window_start_ns: int = -1
    stamp_ns: int = -1
    counts: tuple = ()
    final: bool = False
    roster: tuple = field(default=())     # of RosterEntry

    def count(self, topic):
        """Messages announced on `topic` in this announcement's window (0 if not an output)."""
        try:
            return self.counts[self.outputs.index(topic)]
        except (ValueError, IndexError):
            return 0

    def ticks_at(self, t_ns, since_ns=0):
        """True when this participant has a tick at t_ns (a multiple of its period, from since)."""
        return self.period_ns > 0 and t_ns >= since_ns and t_ns % self.period_ns == 0


def new_instance():
    """A random 64-bit id for this start of a participant (a restart is a new participant)."""
    return int.from_bytes(os.urandom(8), 'little')
