"""Feeding a bag's recorded actuator commands back to a fresh plant in lockstep (no ROS).

The plant publishes /clock t at every step and, at each lockstep tick (t a multiple of the
period), waits until every lockstep command topic has delivered a command stamped >= t; it
applies each command from its stamp on. `CommandFeed.on_tick(t)` says what to send at a tick,
per topic, in stamp order:
  1. every recorded command stamped before t + period not sent yet (the plant steps through
     the whole period after its wait, so it needs them now; early ones wait in its queue);
  2. at a lockstep tick, if the newest command sent is older than t: the next recorded one
     ahead of time if there is one, else the last one again, restamped t (same values: no
     effect on the plant, but its wait ends);
  3. on a repeated tick (the plant's nudge after a lost message): the last ones again.
Reliable delivery keeps each topic in order, so when the plant has the newest command, it has
all those before it: the plant applies the commands at their recorded stamps, as in the run.
"""


class CommandFeed:
    def __init__(self, commands, period_ns):
        """commands: topic -> [(stamp_ns, serialized data)]; period_ns: lockstep period."""
        self.period_ns = int(period_ns)
        self.queues = {t: sorted(items, key=lambda c: c[0]) for t, items in commands.items()}
        self.next = {t: 0 for t in self.queues}
        self.last_sent = {}        # topic -> (stamp_ns, data, restamped)
        self.last_tick = None

    def on_tick(self, t_ns):
        """[(topic, data, stamp_ns, restamp)] to publish now; restamp: the header stamp must be
        set to stamp_ns (a repeated command), else data goes out as recorded."""
        if t_ns == self.last_tick:
            return [(topic, data, stamp, restamp)
                    for topic, (stamp, data, restamp) in self.last_sent.items()]
        self.last_tick = t_ns
        out = []
        lockstep_tick = t_ns % self.period_ns == 0
        for topic, queue in self.queues.items():
            i = self.next[topic]
            while i < len(queue) and queue[i][0] < t_ns + self.period_ns:
                out.append(self._send(topic, queue[i][0], queue[i][1], False))
                i += 1
            if lockstep_tick and self.last_sent.get(topic, (-1,))[0] < t_ns:
                if i < len(queue):
                    out.append(self._send(topic, queue[i][0], queue[i][1], False))
                    i += 1
                elif topic in self.last_sent:
                    out.append(self._send(topic, t_ns, self.last_sent[topic][1], True))
            self.next[topic] = i
        return out

    def _send(self, topic, stamp, data, restamp):
        self.last_sent[topic] = (stamp, data, restamp)
        return topic, data, stamp, restamp

    def exhausted(self):
        return all(self.next[t] >= len(q) for t, q in self.queues.items())


# VesselState field -> initial-state name of VesselModel.initial_state
STATE_TO_INITIAL = {'north': 'north', 'east': 'east', 'down': 'down', 'roll': 'roll',
                    'pitch': 'pitch', 'heading': 'heading', 'surge': 'u', 'sway': 'v',
                    'heave': 'w', 'roll_rate': 'p', 'pitch_rate': 'q', 'yaw_rate': 'r'}


def initial_from_state(state_msg):
    """Initial-state dict from a decoded vessel_msgs/VesselState (its 12 rigid-body states)."""
    return {name: float(getattr(state_msg, field)) for field, name in STATE_TO_INITIAL.items()}
