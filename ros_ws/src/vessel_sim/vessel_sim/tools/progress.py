"""Progress of a long run on the terminal: simulated time, real-time factor and time left (a
tqdm bar on a terminal, one line a minute otherwise)."""
import sys
import time


class Progress:
    def __init__(self, duration, label='simulated', started=None):
        """`started()`: called once, at the first update (the run is stepping)."""
        self.duration = float(duration)
        self.label = label
        self.started = started
        self.t0 = time.monotonic()
        self.last_line = self.t0
        self.bar = None
        if sys.stderr.isatty():
            from tqdm import tqdm
            self.bar = tqdm(total=round(self.duration, 3), unit=' s', desc=label,
                            bar_format='{desc}: {n:.1f}/{total:.1f} s |{bar}| {percentage:3.0f}%'
                            ' [{elapsed}<{remaining}, {postfix}]', postfix='')
        self.sim = 0.0

    def update(self, sim_seconds):
        if self.started is not None:
            self.started, started = None, self.started
            started()
        if sim_seconds <= self.sim:
            return
        self.sim = sim_seconds
        wall = time.monotonic() - self.t0
        rtf = sim_seconds / wall if wall > 0 else 0.0
        if self.bar is not None:
            self.bar.n = round(min(sim_seconds, self.duration), 3)
            self.bar.set_postfix_str(f'{rtf:.1f}x real time', refresh=True)
        elif time.monotonic() - self.last_line >= 60.0:
            self.last_line = time.monotonic()
            left = (self.duration - sim_seconds) / rtf if rtf > 0 else float('inf')
            print(f'{self.label}: {sim_seconds:.0f}/{self.duration:.0f} s '
                  f'({100 * sim_seconds / self.duration:.0f} %), {rtf:.1f}x real time, '
                  f'about {left / 60:.1f} min left', file=sys.stderr, flush=True)

    def close(self):
        if self.bar is not None:
            self.bar.close()


def watch_ticks(node, namespaces, progress):
    """Feed `progress` with the coordinators' announced ticks (the plant's, or the player's),
    heard on the namespaces' `_lockstep` topics: no extra /clock subscription."""
    from vessel_msgs.msg import LockstepAnnouncement
    from ..nodes.common import LOCKSTEP_QOS, LOCKSTEP_TOPIC

    def on_announcement(msg):
        if msg.coordinator and msg.stamp_ns >= 0:
            progress.update(msg.stamp_ns * 1e-9)
    for ns in namespaces:
        node.create_subscription(LockstepAnnouncement, f'{ns.rstrip("/")}/{LOCKSTEP_TOPIC}',
                                 on_announcement, LOCKSTEP_QOS)
