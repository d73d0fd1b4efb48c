"""Time series of a bag, for metrics, plots, comparisons (no ROS).

`read_series(bag, topics=None)` -> {topic: {'t': sim time [s], 'field.sub': values, ...}}:
numeric fields flattened with dots, array elements by index ('thrust.0', 'status.0.level'),
strings left out. 't' is the header stamp when the message has one, else the log time (which the
recorder sets to the /clock time). Messages are decoded with the `rosbags` typestore built from
the schema text stored in the bag (independent of the `mcap` writer); truncated files are read as
far as they go (see reader.py).
"""
import numpy as np
from rosbags.typesys import Stores, get_typestore, get_types_from_idl, get_types_from_msg

from . import msgdefs
from .reader import Bag


class Decoder:
    """CDR bytes -> rosbags message objects, per topic, from the bag's own definitions."""

    def __init__(self, topics):
        self.topics = topics
        self._stores = {}

    def _store(self, topic):
        key = (topic.type, topic.definition)
        store = self._stores.get(key)
        if store is not None:
            return store
        text, encoding = topic.definition, topic.encoding
        if not text:                     # bag without schema text: use the installed .msg
            try:
                text, encoding = msgdefs.full_definition(topic.type), 'ros2msg'
            except msgdefs.DefinitionNotFound:
                text = ''
        if text:
            store = get_typestore(Stores.EMPTY)
            parse = get_types_from_idl if encoding == 'ros2idl' else get_types_from_msg
            store.register(parse(text) if encoding == 'ros2idl' else parse(text, topic.type))
        else:
            store = get_typestore(Stores.ROS2_JAZZY)
        self._stores[key] = store
        return store

    def decode(self, topic_name, data):
        topic = self.topics[topic_name]
        return self._store(topic).deserialize_cdr(data, topic.type)


def flatten(msg, prefix, out):
    """Numeric leaves of a decoded message into out[name] = float."""
    for name in msg.__dataclass_fields__:
        if name == '__msgtype__':
            continue
        value = getattr(msg, name)
        key = f'{prefix}{name}'
        if isinstance(value, (bool, int, float, np.integer, np.floating)):
            out[key] = float(value)
        elif isinstance(value, np.ndarray):
            if value.dtype.kind in 'biuf':
                for i, v in enumerate(value.ravel()):
                    out[f'{key}.{i}'] = float(v)
        elif isinstance(value, (list, tuple)):
            for i, item in enumerate(value):
                if hasattr(item, '__dataclass_fields__'):
                    flatten(item, f'{key}.{i}.', out)
                elif isinstance(item, (bool, int, float)):
                    out[f'{key}.{i}'] = float(item)
        elif hasattr(value, '__dataclass_fields__'):
            flatten(value, key + '.', out)


def message_time(msg, log_ns):
    header = getattr(msg, 'header', None)
    stamp = getattr(header, 'stamp', None)
    if stamp is not None and hasattr(stamp, 'nanosec'):
        return stamp.sec + stamp.nanosec * 1e-9
    return log_ns * 1e-9


def read_series(bag, topics=None):
    """Series dict of every (or the listed) topic of a bag directory or .mcap file."""
    if not isinstance(bag, Bag):
        bag = Bag(bag)
    decoder = Decoder(bag.topics)
    rows = {}
    for log_ns, topic, data in bag.messages(topics):
        msg = decoder.decode(topic, data)
        flat = {}
        flatten(msg, '', flat)
        rows.setdefault(topic, []).append((message_time(msg, log_ns), flat))
    series = {}
    for topic, items in rows.items():
        items.sort(key=lambda item: item[0])      # stable: equal stamps keep log order
        keys = {}
        for _, flat in items:
            for k in flat:
                keys.setdefault(k, None)
        out = {'t': np.array([t for t, _ in items])}
        for k in keys:
            out[k] = np.array([flat.get(k, np.nan) for _, flat in items])
        series[topic] = out
    return series
