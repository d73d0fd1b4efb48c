"""A run's time series kept as numpy columns, straight from the CDR bytes of its messages (no
ROS, no Python object per message).

    cols = Columns()
    cols.add_topic('/rov/imu/data', 'sensor_msgs/msg/Imu', definition)   # ros2msg text
    cols.add('/rov/imu/data', log_ns, data)          # per message, in log-time order
    series = cols.series()       # {topic: {'t': ..., 'orientation.x': ..., ...}}, as read_series

`add` reads only the message's string and sequence lengths (its layout key, cdr_layout.py) and
appends the bytes to the pending batch of that layout; a batch is decoded with numpy.frombuffer
when it is full (BATCH_ROWS or BATCH_BYTES) and when the series are read. Each field is a
`Column`: runs of one value are held once (covariances, counts, a constant command), varying
runs as arrays in the field's own dtype. `series()` makes float64 arrays only when a field is
read (`Series`).

What `series` returns equals read_series's contract: per topic 't' (the header stamp if the
message has a header, else the log time), then each numeric leaf flattened with dots, array and
sequence elements by index, strings left out; rows sorted by t (stable); a sequence element
absent from some messages is NaN there; the keys in the order of first appearance over the
sorted rows.
"""
import functools
import struct
from array import array
from collections.abc import Mapping

import numpy as np

from .cdr_layout import LayoutError, Walker, typestore

BATCH_ROWS = 4096
BATCH_BYTES = 1 << 18
MIN_RUN = 1024              # first capacity of a varying run [rows]; it doubles up to MAX_RUN
MAX_RUN = 1 << 20
MAX_LAYOUTS = 256           # layouts kept per topic (a text field of varying length makes many)
NAN = np.float64(np.nan).tobytes()
STAMP = ('header.stamp.sec', 'header.stamp.nanosec')


def _f8(value):
    """The 8 bytes of a one-element array's value as float64 (the value held by a constant)."""
    return value.astype(np.float64).tobytes()


class Column:
    """One field's values over a topic's rows: finished parts, then the current part, which
    is either a run of one value from row `start` on (held once, `value` = its float64 bytes,
    extending to whatever rows the topic has), or a growing array `run[:used]`."""

    __slots__ = ('parts', 'start', 'value', 'run', 'used')

    def __init__(self, value=NAN):
        self.parts = []          # (count, value bytes) or an array, in row order
        self.start, self.value = 0, value
        self.run, self.used = None, 0

    def hold(self, row, value):
        """Rows from `row` on hold `value` (float64 bytes)."""
        if self.run is None:
            if value == self.value:
                return
            self._end_constant(row)
        else:
            self._end_run()
        self.start, self.value = row, value

    def append(self, row, values):
        """Rows row .. row + len(values) - 1 hold `values`."""
        m = len(values)
        run = self.run
        if run is None:
            self._end_constant(row)
            self._new_run(row, values.dtype, m)
        elif run.dtype != values.dtype or (self.used + m > len(run) and len(run) >= MAX_RUN):
            self._end_run()
            self._new_run(row, values.dtype, m)
        elif self.used + m > len(run):
            grown = np.empty(max(2 * len(run), self.used + m), run.dtype)
            grown[:self.used] = run[:self.used]
            self.run = grown
        self.run[self.used:self.used + m] = values
        self.used += m

    def block(self, row, values):
        """Like append, but a block of one value is held once."""
        bits = values.view(np.uint64)
        if (bits == bits[0]).all():
            self.hold(row, values[:1].tobytes())
        else:
            self.append(row, values)

    def _end_constant(self, row):
        if row > self.start:
            self.parts.append((row - self.start, self.value))

    def _new_run(self, row, dtype, m):
        self.start, self.value = row, None
        self.run, self.used = np.empty(max(m, MIN_RUN), dtype), 0

    def _end_run(self):
        run = self.run[:self.used]
        self.parts.append(run if self.used == len(self.run) else run.copy())
        self.run, self.used = None, 0

    def snapshot(self, n):
        """The parts covering rows 0 .. n - 1, unchanged by later additions."""
        if self.run is None:
            return self.parts + [(n - self.start, self.value)]
        return self.parts + [self.run[:self.used]]

    def held(self):
        """Number of values stored."""
        return sum(1 if isinstance(p, tuple) else len(p) for p in self.parts) + \
            (1 if self.run is None else self.used)

    def nbytes(self):
        """Bytes of the values stored (a growing run's spare capacity left out)."""
        return sum(8 if isinstance(p, tuple) else p.nbytes for p in self.parts) + \
            (8 if self.run is None else self.run[:self.used].nbytes)


def materialize(parts, n, order=None):
    """float64 array of a column's parts (n rows), rows taken in `order` if given."""
    if len(parts) == 1 and isinstance(parts[0], tuple):
        return np.full(n, np.frombuffer(parts[0][1], np.float64)[0])
    out = np.empty(n)
    pos = 0
    for part in parts:
        if isinstance(part, tuple):
            out[pos:pos + part[0]] = np.frombuffer(part[1], np.float64)[0]
            pos += part[0]
        else:
            out[pos:pos + len(part)] = part
            pos += len(part)
    return out if order is None else out[order]


class Layout:
    """One wire layout of a topic's messages, and its pending batch of raw messages."""

    __slots__ = ('slot', 'dtype', 'names', 'constants', 'keyset', 'size', 'byte_index',
                 'starts', 'live', 'buf')

    def __init__(self, leaves, size, keyset):
        self.slot, self.size, self.keyset = 0, size, keyset    # slot: its index in the batch
        self.constants = [(name, value) for name, d, value in leaves if d == 'c']
        leaves = [leaf for leaf in leaves if leaf[1] != 'c']
        self.names = [name for name, _, _ in leaves]
        self.dtype = np.dtype({'names': self.names, 'formats': [d for _, d, _ in leaves],
                               'offsets': [o for _, _, o in leaves], 'itemsize': size})
        index = [np.arange(o, o + np.dtype(d).itemsize) for _, d, o in leaves]
        self.byte_index = np.concatenate(index) if index else np.zeros(0, np.intp)
        self.starts = np.cumsum([0] + [len(i) for i in index[:-1]]).astype(np.intp)
        self.live = np.zeros(len(leaves), bool)    # fields appended (varying) at the last flush
        self.buf = bytearray()


@functools.lru_cache(maxsize=256)
def _compiled(type_name, definition, encoding):
    """(Walker, whether the type has a header stamp) of a type (parsing a definition is slow:
    topics of one type share it)."""
    defs = typestore(type_name, definition, encoding).fielddefs
    walker = Walker(defs, type_name)
    stamp = None
    header = dict(defs[type_name][1]).get('header')
    if header is not None and header[1] in defs:
        stamp = dict(defs[header[1]][1]).get('stamp')
    stamped = stamp is not None and stamp[1] in defs and \
        {'sec', 'nanosec'} <= set(dict(defs[stamp[1]][1]))
    return walker, stamped


class Topic:
    """One topic's columns and pending messages."""

    def __init__(self, name, type_name, definition, encoding):
        self.name, self.type, self.definition = name, type_name, definition
        try:
            self.walker, self.stamped = _compiled(type_name, definition, encoding)
        except LayoutError as err:
            raise LayoutError(f'{name}: {err}') from None
        self.key = self.walker.key
        self.layouts = {}           # layout key -> Layout
        self.keysets = {}           # names tuple -> keyset id
        self.keyset_names = []
        self.columns = {}           # name -> Column, in order of first appearance
        self.keyset_column = Column(np.float64(0).tobytes())
        self.log_column = None if self.stamped else Column()
        self.rows = 0               # rows in the columns
        self.pending = 0            # rows waiting in the layouts' buffers
        self.pending_bytes = 0
        self.touched = []           # layouts with pending rows, in order of first use
        self.row_layout = array('H')
        self.log = array('q')
        self.ref, self.ref_layout = None, None   # last row of the last single-layout batch

    def add(self, log_ns, data):
        try:
            key = self.key(data)
        except (struct.error, IndexError, LayoutError) as err:
            raise LayoutError(f'{self.name}: a message of {len(data)} bytes does not fit '
                              f'{self.type} ({err})') from None
        layout = self.layouts.get(key)
        if layout is None:
            layout = self._new_layout(key, data)
        if not layout.buf:
            layout.slot = len(self.touched)
            self.touched.append(layout)
        layout.buf += data
        self.row_layout.append(layout.slot)
        self.log.append(log_ns)
        self.pending += 1
        self.pending_bytes += len(data)
        if self.pending >= BATCH_ROWS or self.pending_bytes >= BATCH_BYTES:
            self.flush()

    def _new_layout(self, key, data):
        try:
            leaves = self.walker.leaves(data)
        except LayoutError as err:
            raise LayoutError(f'{self.name}: {err}') from None
        names = tuple(name for name, _, _ in leaves)
        keyset = self.keysets.setdefault(names, len(self.keysets))
        if keyset == len(self.keyset_names):
            self.keyset_names.append(names)
        for name in names:
            if name not in self.columns:
                self.columns[name] = Column()       # NaN in the rows before
        if len(self.layouts) >= MAX_LAYOUTS:     # the pending batch keeps those it uses
            self.layouts = {}
        layout = self.layouts[key] = Layout(leaves, len(data), keyset)
        return layout

    def flush(self):
        """Decode the pending messages into the columns."""
        m, r0 = self.pending, self.rows
        if not m:
            return
        if len(self.touched) == 1:
            self._flush_one(self.touched[0], m, r0)
        else:
            self._flush_mixed(m, r0)
        if self.log_column is not None:
            self.log_column.append(r0, np.frombuffer(self.log, np.int64))
        for layout in self.touched:
            layout.buf = bytearray()
        self.touched = []
        self.row_layout, self.log = array('H'), array('q')
        self.rows += m
        self.pending = self.pending_bytes = 0

    def _flush_one(self, layout, m, r0):
        """A batch of one layout: the fields that neither vary in it nor changed since the last
        batch cost nothing."""
        raw = np.frombuffer(layout.buf, np.uint8).reshape(m, layout.size)
        values = np.frombuffer(layout.buf, layout.dtype, m)
        names = layout.names
        if names:
            index, starts = layout.byte_index, layout.starts
            varies = np.logical_or.reduceat((raw[1:] != raw[0]).any(axis=0)[index], starts) \
                if m > 1 else np.zeros(len(names), bool)
            if self.ref_layout is layout:
                changed = varies | layout.live | \
                    np.logical_or.reduceat((raw[0] != self.ref)[index], starts)
            else:
                changed = np.ones(len(names), bool)
            columns = self.columns
            for i in np.flatnonzero(changed):
                column = columns[names[i]]
                if varies[i]:
                    column.append(r0, values[names[i]])
                else:
                    column.hold(r0, _f8(values[names[i]][:1]))
            layout.live = varies
        for name, value in layout.constants:
            self.columns[name].hold(r0, value)
        if len(self.columns) != len(names) + len(layout.constants):   # other layouts' fields
            present = set(names) | {name for name, _ in layout.constants}
            for name, column in self.columns.items():
                if name not in present:
                    column.hold(r0, NAN)
        self.keyset_column.hold(r0, np.float64(layout.keyset).tobytes())
        self.ref, self.ref_layout = raw[-1].copy(), layout

    def _flush_mixed(self, m, r0):
        ids = np.frombuffer(self.row_layout, np.uint16)
        blocks = {}
        for layout in self.touched:
            rows = np.flatnonzero(ids == layout.slot)
            values = np.frombuffer(layout.buf, layout.dtype, len(rows))
            filled = [(name, values[name]) for name in layout.names] + \
                [(name, np.frombuffer(value, np.float64)[0]) for name, value in layout.constants]
            for name, v in filled:
                if name not in blocks:
                    blocks[name] = np.full(m, np.nan)
                blocks[name][rows] = v
        for name, column in self.columns.items():
            block = blocks.get(name)
            if block is None:
                column.hold(r0, NAN)
            else:
                column.block(r0, block)
        keysets = np.array([layout.keyset for layout in self.touched], np.float64)
        self.keyset_column.block(r0, keysets[ids])
        self.ref, self.ref_layout = None, None

    def series(self):
        """The topic's Series (it has a message)."""
        self.flush()
        n = self.rows
        if self.stamped:
            sec, nanosec = (materialize(self.columns[k].snapshot(n), n) for k in STAMP)
            t = sec + nanosec * 1e-9
        else:
            t = materialize(self.log_column.snapshot(n), n) * 1e-9
        order = None
        if n > 1 and (t[1:] < t[:-1]).any():
            order = np.argsort(t, kind='stable')
            t = t[order]
        names = self._key_order(n, order)
        return Series(n, t, order, {name: self.columns[name].snapshot(n) for name in names})

    def _key_order(self, n, order):
        parts = self.keyset_column.snapshot(n)
        if len(parts) == 1 and isinstance(parts[0], tuple):
            return self.keyset_names[int(np.frombuffer(parts[0][1], np.float64)[0])]
        ids = materialize(parts, n, order)
        found, first = np.unique(ids, return_index=True)
        names = {}
        for keyset in found[np.argsort(first)]:
            names.update(dict.fromkeys(self.keyset_names[int(keyset)]))
        return tuple(names)

    def held(self):
        self.flush()
        return {name: column.held() for name, column in self.columns.items()}

    def nbytes(self):
        self.flush()
        extra = [self.keyset_column] + ([self.log_column] if self.log_column else [])
        return sum(c.nbytes() for c in list(self.columns.values()) + extra)


class Series(Mapping):
    """One topic's series: 't' and each field as float64 arrays, made when read (a field held
    once is materialised with np.full); iteration gives 't' then the fields in order. A field
    named 't' stands for 't', as it always has in read_series."""

    def __init__(self, n, t, order, parts):
        self._n, self._order = n, order
        self._parts = {'t': t, **parts}

    def __getitem__(self, key):
        part = self._parts[key]
        return part if isinstance(part, np.ndarray) else \
            materialize(part, self._n, self._order)

    def __contains__(self, key):
        return key in self._parts

    def __iter__(self):
        return iter(self._parts)

    def __len__(self):
        return len(self._parts)

    def __repr__(self):
        return f'Series({self._n} rows: {", ".join(self)})'


class Columns:
    """The accumulator: topics first (add_topic), then every message (add), in log-time order
    per topic; `series()` at any time."""

    def __init__(self):
        self._types = {}        # name -> type, of every declared topic
        self._topics = {}       # name -> Topic, of the topics that have a message, in order
        self._add = {}          # name -> its add (the first message's makes the Topic first)

    def add_topic(self, name, type_name, definition, encoding='ros2msg'):
        """Declare a topic: its type (pkg/msg/Type) and schema text (ros2msg with its
        dependencies; '' looks up the installed definition). Again with the same type: no-op.
        The definition is laid out at the topic's first message (a bag's topic that has none
        is never parsed)."""
        known = self._types.get(name)
        if known is not None:
            if known != type_name:
                raise ValueError(f'{name}: added as {known}, now as {type_name}')
            return
        self._types[name] = type_name

        def first(log_ns, data):
            topic = Topic(name, type_name, definition, encoding)
            self._topics[name] = topic
            self._add[name] = topic.add
            topic.add(log_ns, data)
        self._add[name] = first

    def add(self, topic, log_ns, data):
        """One message: its log time [ns] and serialized CDR bytes."""
        try:
            self._add[topic](log_ns, data)
        except KeyError:
            if topic in self._add:
                raise
            raise KeyError(f'{topic}: not declared with add_topic') from None

    def series(self, topics=None):
        """{topic: Series} of every (or the listed) topic that has a message, in the order of
        their first message."""
        return {name: topic.series() for name, topic in self._topics.items()
                if (topics is None or name in topics) and topic.rows + topic.pending}

    def held(self, topic):
        """{field: number of values stored} (1 for a field held once)."""
        return self._topics[topic].held()

    def nbytes(self):
        """Bytes of the stored values (all topics)."""
        return sum(t.nbytes() for t in self._topics.values())
