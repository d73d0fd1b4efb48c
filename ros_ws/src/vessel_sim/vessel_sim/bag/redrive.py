"""Feeding a bag's recorded actuator commands back to a fresh plant in lockstep (no ROS).

The feed is a lockstep participant (runtime/replay_commands.py): at each of its ticks it sends
every recorded command stamped before its next tick, as recorded, and announces them in the
windows of their stamps; the plant, which applies each command from its stamp on, waits for
them (docs/lockstep.md), so the commands apply at their recorded stamps, as in the run.
"""


class CommandFeed:
    def __init__(self, commands, period_ns):
        """commands: topic -> [(stamp_ns, command)]; period_ns: the tick period."""
        self.period_ns = int(period_ns)
        self.queues = {t: sorted(items, key=lambda c: c[0]) for t, items in commands.items()}
        self.next = {t: 0 for t in self.queues}

    def on_tick(self, t_ns):
        """[(topic, command)] to publish at tick t_ns: every command stamped before the next
        tick not sent yet, in stamp order."""
        out = []
        for topic, queue in self.queues.items():
            i = self.next[topic]
            while i < len(queue) and queue[i][0] < t_ns + self.period_ns:
                out.append((topic, queue[i][1]))
                i += 1
            self.next[topic] = i
        return out

    def exhausted(self):
        return all(self.next[t] >= len(q) for t, q in self.queues.items())


# VesselState field -> initial-state name of VesselModel.initial_state
STATE_TO_INITIAL = {'north': 'north', 'east': 'east', 'down': 'down', 'roll': 'roll',
                    'pitch': 'pitch', 'heading': 'heading', 'surge': 'u', 'sway': 'v',
                    'heave': 'w', 'roll_rate': 'p', 'pitch_rate': 'q', 'yaw_rate': 'r'}


def initial_from_state(state_msg):
    """Initial-state dict from a decoded vessel_msgs/VesselState (its 12 rigid-body states)."""
    return {name: float(getattr(state_msg, field)) for field, name in STATE_TO_INITIAL.items()}
