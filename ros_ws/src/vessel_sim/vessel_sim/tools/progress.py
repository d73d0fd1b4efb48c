"""Progress of a long run on the terminal: simulated time, real-time factor and time left (a
tqdm bar on a terminal, one line a minute otherwise); and the run's simulated time so far in a
small file of its logs (`logs/sim_time`), which a campaign's client reads while the case runs."""
import os
import sys
import time

SIM_TIME = 'sim_time'       # in a run's logs/: its simulated time so far [s]


def sim_time_path(out_dir):
    return os.path.join(out_dir, 'logs', SIM_TIME)


class SimTimeFile:
    """A run's simulated time [s] in a file, rewritten at most every `every` s of wall time
    (a run reports every simulated second, a fast one hundreds of times a wall second) and
    replaced atomically, so a reader sees the last value or the one before, never a part."""

    def __init__(self, path, every=0.5):
        self.path, self.every = path, every
        self.last = -float('inf')
        os.makedirs(os.path.dirname(path), exist_ok=True)

    def update(self, sim_seconds, force=False):
        if force or time.monotonic() - self.last >= self.every:
            self.last = time.monotonic()
            tmp = f'{self.path}.tmp'
            with open(tmp, 'w') as f:
                f.write(f'{sim_seconds:.3f}\n')
            os.replace(tmp, self.path)


def read_sim_time(path):
    """The simulated time a run's file holds, 0 when there is none yet."""
    try:
        with open(path) as f:
            return float(f.read())
    except (OSError, ValueError):
        return 0.0


class Progress:
    """`show`: on the terminal; `record`: also into that SimTimeFile path."""

    def __init__(self, duration, label='simulated', show=True, record=None):
        self.duration = float(duration)
        self.label = label
        self.show = show
        self.record = SimTimeFile(record) if record else None
        self.t0 = time.monotonic()
        self.last_line = self.t0
        self.bar = None
        if show and sys.stderr.isatty():
            from tqdm import tqdm
            self.bar = tqdm(total=round(self.duration, 3), unit=' s', desc=label,
                            bar_format='{desc}: {n:.1f}/{total:.1f} s |{bar}| {percentage:3.0f}%'
                            ' [{elapsed}<{remaining}, {postfix}]', postfix='')
        self.sim = 0.0

    def update(self, sim_seconds):
        if sim_seconds <= self.sim:
            return
        self.sim = sim_seconds
        if self.record:
            self.record.update(sim_seconds)
        if not self.show:
            return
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
        if self.record:
            self.record.update(self.sim, force=True)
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
