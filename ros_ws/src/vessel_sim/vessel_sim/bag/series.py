"""Time series of a bag, for metrics, plots, comparisons (no ROS).

`read_series(bag, topics=None)` -> {topic: {'t': sim time [s], 'field.sub': values, ...}}:
numeric fields flattened with dots, array elements by index ('thrust.0', 'status.0.level'),
strings left out. 't' is the header stamp when the message has one, else the log time (which the
recorder sets to the /clock time). The CDR bytes are decoded straight into numpy columns
(columns.py) from the schema text stored in the bag (independent of the `mcap` writer); each
topic's value is a read-only mapping whose arrays are made when read. Truncated files are read
as far as they go (see reader.py). `Decoder` gives single messages as rosbags objects.
"""
from .cdr_layout import typestore
from .columns import Columns
from .reader import Bag


class Decoder:
    """CDR bytes -> rosbags message objects, per topic, from the bag's own definitions."""

    def __init__(self, topics):
        self.topics = topics
        self._stores = {}

    def decode(self, topic_name, data):
        topic = self.topics[topic_name]
        key = (topic.type, topic.definition)
        if key not in self._stores:
            self._stores[key] = typestore(topic.type, topic.definition, topic.encoding)
        return self._stores[key].deserialize_cdr(data, topic.type)


def read_series(bag, topics=None):
    """Series of every (or the listed) topic of a bag directory or .mcap file."""
    if not isinstance(bag, Bag):
        bag = Bag(bag)
    columns = Columns()
    for name, topic in bag.topics.items():
        if topics is None or name in topics:
            columns.add_topic(name, topic.type, topic.definition, topic.encoding)
    add = columns.add
    for log_ns, topic, data in bag.messages(topics):
        add(topic, log_ns, data)
    return columns.series()
