"""Messages inside one process (the library loop): every publication is recorded by the sinks as
its CDR bytes, encoded once, and handed to each in-process reader of its topic as a message
object of the reader's own, built from the values (runtime/messages.py), never decoded back.

A sink has `add_topic(name, type_name, qos)` and `write(name, log_ns, data)` (bag/writer.py
BagWriter and the columns of a run's measures).
"""
from ..bag.msgdefs import stamp_reader


def type_name(cls):
    return f'{cls.__module__.split(".")[0]}/msg/{cls.__name__}'


class ColumnsSink:
    """A run's measures: every message into numpy columns (bag/columns.py), per topic and
    field, read back by `columns.series()` without the bag."""

    def __init__(self, columns):
        self.columns = columns
        self.write = columns.add

    def add_topic(self, name, type_name, qos):
        self.columns.add_topic(name, type_name, '')      # the installed definition


class MemoryBus:
    def __init__(self, sinks=()):
        self.sinks = list(sinks)
        self.readers = {}        # topic -> [callback(topic, log_ns, msg)]
        self.types = {}
        self.stamps = {}         # topic -> how to read a message's time (None: headerless)
        self.clock_ns = 0

    def topic(self, name, msg_type, qos):
        if name not in self.types:
            self.types[name] = msg_type
            self.stamps[name] = stamp_reader(type_name(msg_type))
            for sink in self.sinks:
                sink.add_topic(name, type_name(msg_type), [qos])

    def subscribe(self, name, callback):
        self.readers.setdefault(name, []).append(callback)

    def publish(self, name, out, t_ns=None):
        """Record `out` (Encoded) at t_ns, else at its time as the recorder reads it (header
        stamp, first transform), else at the latest /clock; then deliver it."""
        data = out.data
        stamp = t_ns
        if stamp is None and self.stamps[name] is not None:
            stamp = self.stamps[name](data)
        if stamp is None:
            stamp = self.clock_ns
        elif name == '/clock':
            self.clock_ns = stamp
        for sink in self.sinks:
            sink.write(name, stamp, data)
        for callback in self.readers.get(name, ()):
            callback(name, stamp, out.message())
