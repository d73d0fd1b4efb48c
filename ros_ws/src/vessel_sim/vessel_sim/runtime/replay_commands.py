"""Replays a bag's recorded actuator commands to a plant, as a lockstep law (scripts/replay
plant): at each tick, the commands stamped before the next tick that have not been sent yet
(bag/redrive.py), as message objects equal to the recorded ones, so that they serialize to the
recorded bytes. Each keeps its recorded stamp: it is sent at a tick at or before its stamp, and
one recorded unstamped (stamp zero) is sent at the first tick, t = 0.
Parameters: bag (the recorded bag), namespace (of the recorded vessel, e.g. /rov), rate [Hz].
"""
from ..bag.reader import Bag, BagReadError
from ..bag.redrive import CommandFeed
from ..bag.series import Decoder
from ..bag.stamps import cdr_stamp_ns
from ..models.base import ParameterError
from .law import Law
from .messages import Encoded
from .vessel import COMMAND_TOPICS


def recorded_commands(bag, ns):
    """{command topic relative to ns: [(stamp, message)]} of the bag's non-empty cmd/* topics."""
    out = {}
    decoder = Decoder(bag.topics)
    for rel, (msg_class, *_) in COMMAND_TOPICS.items():
        topic = f'{ns.rstrip("/")}/{rel}'
        if topic in bag.topics:
            items = [(cdr_stamp_ns(data),
                      Encoded.of(decoder.decode(topic, data), msg_class).message())
                     for _, _, data in bag.messages([topic])]
            if items:
                out[rel] = items
    return out


class ReplayCommands(Law):
    node_name = 'replay_commands'

    def __init__(self, params, context):
        super().__init__(params, context)
        path = params.string('bag', 'bag')
        ns = params.string('namespace', '/')
        try:
            commands = recorded_commands(Bag(path), ns)
        except BagReadError as e:
            raise ParameterError('bag', path, f'a readable bag ({e})') from None
        if not commands:
            raise ParameterError('bag', path, f'a bag with {ns}/cmd/* actuator commands')
        self.feed = CommandFeed(commands, self.period_ns)
        for topic in commands:
            self.publish(topic, COMMAND_TOPICS[topic][0])

    def compute(self, t_ns):
        return self.feed.on_tick(t_ns)
