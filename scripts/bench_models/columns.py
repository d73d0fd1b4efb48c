"""scripts/bench figures: the run's time series as numpy columns (vessel_sim/bag/columns.py):
the cost of Columns.add per message of the types a run records most, the bytes held per recorded
sample, and read_series of a 60 s ROV library run's bag."""
import tempfile
import time

from vessel_sim.bag.columns import Columns
from vessel_sim.bag.reader import Bag
from vessel_sim.bag.series import read_series
from vessel_sim.runtime import library
from vessel_sim.scenario import load_scenario

TOPICS = ('/rov/imu/data', '/rov/odom', '/tf', '/diagnostics')


def _add_cost(bag, name, messages=20000, repeats=3):
    """Best of `repeats`: microseconds per add over `messages` adds of the topic's messages
    (repeated, later copies shifted in log time), the series' reading included."""
    topic = bag.topics[name]
    recorded = [(t, data) for t, _, data in bag.messages([name])]
    copies = max(1, messages // len(recorded))
    best = float('inf')
    for _ in range(repeats):
        columns = Columns()
        columns.add_topic(name, topic.type, topic.definition, topic.encoding)
        t0 = time.perf_counter()
        for k in range(copies):
            for t, data in recorded:
                columns.add(name, t + k * 10**12, data)
        columns.series()
        best = min(best, (time.perf_counter() - t0) / (copies * len(recorded)))
    return best * 1e6


def bench():
    with tempfile.TemporaryDirectory() as out:
        world = load_scenario('rov_station_keeping', ['duration=60', 'plots=null'])
        bag = Bag(library.run(world, out))
        rows = [(f'Columns.add, {bag.topics[n].type.split("/")[-1]} ({n}): us per message',
                 round(_add_cost(bag, n), 2)) for n in TOPICS]
        columns = Columns()
        for name, topic in bag.topics.items():
            columns.add_topic(name, topic.type, topic.definition, topic.encoding)
        count = 0
        for t, name, data in bag.messages():
            columns.add(name, t, data)
            count += 1
        rows.append(('columns of the 60 s ROV run: bytes held per recorded sample',
                     round(columns.nbytes() / count, 1)))
        t0 = time.perf_counter()
        read_series(bag.path)
        rows.append((f'read_series of the 60 s ROV run ({count} messages): s',
                     round(time.perf_counter() - t0, 3)))
    return rows
