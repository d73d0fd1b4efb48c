"""Waiting on conditions outside the probe node (graph.py `spin_until` waits on what the probe
receives): a predicate polled until a deadline, and what a bag being written holds on disk."""
import time

from vessel_sim.bag.reader import Bag
from vessel_sim.bag.series import read_series


def wait_until(predicate, timeout):
    """Poll predicate() until it is true or timeout [s] has passed; returns predicate()."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.05)
    return bool(predicate())


def on_disk(bag_dir, topics):
    """{topic: log times [s]} readable from the bag as it is on disk now, through the salvage
    path ({} before its first chunk is written)."""
    try:
        series = read_series(Bag(str(bag_dir)), list(topics))
    except Exception:          # nothing readable yet
        return {}
    return {t: series[t]['t'] for t in topics if t in series}
