"""Serialized ROS 2 messages (CDR, little endian, as rmw_fastrtps puts them on the wire), from
plain values or from message objects. No rclpy.

Every node of the emulator publishes through this one serializer (the plant from plain values:
building an Imu object and converting it costs ten times the encoding; the participants from
their messages), and the library loop writes the same bytes to its bag, so the two are
identical by construction. Padding bytes are zero (rclpy.serialization leaves them as it finds
the buffer), and the payload is padded to a multiple of 4 bytes, as a reader receives it from
Fast DDS. tests/test_cdr.py checks every encoder against the independent serializer of the
rosbags library.

    enc = Encoder(Imu)
    data = enc.encode([sec, nanosec, 'imu_link', qx, qy, qz, qw, *cov9, wx, wy, wz, ...])
    data = enc.encode_msg(imu_message)

Values are the message's fields depth first, in declaration order: one per primitive or string,
one per element of a fixed array, one list per sequence (a sequence of messages: a list of
value lists).

Speed: the strings and the sequence lengths of a message fix all its paddings, so an encoder
keeps, per such shape seen (up to MAX_SHAPES), one struct for the whole message: one pack call
instead of one per run of primitives (an Imu: 2 us instead of 8). Beyond MAX_SHAPES shapes
(texts that change, as diagnostics), messages are encoded field by field.
"""
import functools
import importlib
import operator
import re
import struct

HEADER = b'\x00\x01\x00\x00'        # CDR, little endian, no options
MAX_SHAPES = 64     # whole-message packers kept per type (strings differ per shape)
PRIMITIVES = {'boolean': '?', 'octet': 'c', 'byte': 'c', 'uint8': 'B',   # byte: bytes([v])
              'int8': 'b', 'uint16': 'H', 'int16': 'h', 'uint32': 'I', 'int32': 'i',
              'uint64': 'Q', 'int64': 'q', 'float': 'f', 'double': 'd'}
_ARRAY = re.compile(r'^(\w+)\[(\d+)\]$')
_SEQUENCE = re.compile(r'^sequence<([\w/]+)(?:, \d+)?>$')


def message_class(name):
    """'pkg/Type' or 'pkg/msg/Type' -> the class."""
    parts = name.split('/')
    return getattr(importlib.import_module(f'{parts[0]}.msg'), parts[-1])


class _Fixed:
    """A run of primitives: one struct per start offset modulo 8 (the paddings depend on it)."""

    def __init__(self, fmts):
        self.count = len(fmts)
        self.structs = []
        for start in range(8):
            pos, fmt = start, '<'
            for f in fmts:
                size = struct.calcsize(f)
                pad = -pos % size
                fmt += 'x' * pad + f
                pos += pad + size
            self.structs.append(struct.Struct(fmt))


def _layout(cls, out, path=()):
    """Append the class's flat layout: ('p', fmt, path) primitives, ('s', None, path) strings,
    ('q', fmt, path) sequences of primitives, ('qs', None, path) of strings, ('qm', Encoder,
    path) of messages; `path`: the attribute names (and array index) leading to the value."""
    for name, kind in cls.get_fields_and_field_types().items():
        here = path + (name,)
        if kind in PRIMITIVES:
            out.append(('p', PRIMITIVES[kind], here))
        elif kind == 'string':
            out.append(('s', None, here))
        elif (m := _ARRAY.match(kind)) and m.group(1) in PRIMITIVES:
            out.extend(('p', PRIMITIVES[m.group(1)], here + (i,)) for i in range(int(m.group(2))))
        elif (m := _SEQUENCE.match(kind)):
            item = m.group(1)
            if item in PRIMITIVES:
                out.append(('q', PRIMITIVES[item], here))
            elif item == 'string':
                out.append(('qs', None, here))
            else:
                out.append(('qm', encoder(message_class(item)), here))
        elif '/' in kind:
            _layout(message_class(kind), out, here)
        else:
            raise ValueError(f'{cls.__name__}.{name}: field type {kind} not supported')
    return out


class Encoder:
    def __init__(self, msg_class, max_shapes=MAX_SHAPES):
        """`max_shapes`: whole-message packers kept (0: every message encoded field by
        field)."""
        self.msg_class = msg_class
        self.max_shapes = max_shapes
        self.layout = _layout(msg_class, [])
        self.ops = []
        run = []
        for kind, fmt, _ in self.layout:
            if kind == 'p':
                run.append(fmt)
                continue
            if run:
                self.ops.append(_Fixed(run))
                run = []
            self.ops.append((kind, fmt))
        if run:
            self.ops.append(_Fixed(run))
        self._getters = _getters(self.layout)
        # whole-message packers by shape (below)
        self._dynamic = [(i, kind, fmt) for i, (kind, fmt, _) in enumerate(self.layout)
                         if kind != 'p']
        self._packers = {}
        strings = [i for i, kind, _ in self._dynamic if kind == 's']
        if len(strings) == len(self._dynamic):     # strings only: they are the shape
            self.shape = operator.itemgetter(*strings) if strings else _no_shape

    def shape(self, values):
        """What fixes the paddings: the strings, the lengths of the sequences of primitives and
        the shapes of the messages of a sequence."""
        return tuple([values[i] if kind == 's' else len(values[i]) if kind == 'q'
                      else tuple(values[i]) if kind == 'qs'
                      else tuple([enc.shape(item) for item in values[i]])
                      for i, kind, enc in self._dynamic])

    def encode(self, values):
        packers = self._packers
        key = self.shape(values)
        packer = packers.get(key)
        if packer is None and len(packers) < self.max_shapes:
            packer = packers[key] = _Packer(self.layout, key if isinstance(key, tuple) else (key,))
        if packer is not None:
            return packer.pack(values)
        parts = [HEADER]
        end = self._body(values, 0, parts)
        parts.append(b'\x00' * (-end % 4))     # DDS carries payloads in multiples of 4 bytes
        return b''.join(parts)

    def encode_msg(self, msg):
        return self.encode(self.values(msg))

    def values(self, msg):
        """The flat values of a message object, in the encoder's order."""
        out = []
        for kind, get, extra in self._getters:
            v = get(msg)
            if kind == 'p' or kind == 's':
                out.append(v)
            elif kind == 'a':
                out.extend(v)
            elif kind == 'qm':
                out.append([extra.values(item) for item in v])
            else:
                out.append(list(v))
        return out

    def _body(self, values, off, parts):
        """Append the encoded values at payload offset `off`; returns the offset after."""
        i = 0
        for op in self.ops:
            if isinstance(op, _Fixed):
                chunk = op.structs[off % 8].pack(*values[i:i + op.count])
                i += op.count
            elif op[0] == 'qm':
                chunk = _align_count(off, len(values[i]))
                parts.append(chunk)
                off += len(chunk)
                for item in values[i]:
                    off = op[1]._body(item, off, parts)
                i += 1
                continue
            else:
                chunk = _dynamic(op[0], op[1], values[i], off)
                i += 1
            parts.append(chunk)
            off += len(chunk)
        return off

@functools.lru_cache(maxsize=None)
def encoder(msg_class):
    """The (shared) encoder of a message class."""
    return Encoder(msg_class)


def serialize(msg):
    """A message object's CDR bytes (zero padding)."""
    return encoder(type(msg)).encode_msg(msg)


def _align_count(off, n):
    return b'\x00' * (-off % 4) + struct.pack('<I', n)


def _string(text, off):
    data = text.encode() + b'\x00'
    return _align_count(off, len(data)) + data


def _dynamic(kind, fmt, value, off):
    if kind == 's':
        return _string(value, off)
    head = _align_count(off, len(value))
    off += len(head)
    if kind == 'qs':
        parts = [head]
        for text in value:
            part = _string(text, off)
            parts.append(part)
            off += len(part)
        return b''.join(parts)
    size = struct.calcsize(fmt)
    pad = -off % size if value else 0
    return head + b'\x00' * pad + struct.pack(f'<{len(value)}{fmt}', *value)


def _no_shape(values):
    return ()


class _Packer:
    """A whole message of one shape (Encoder.shape), which fixes every padding and every offset:
    the bytes of its header, strings, counts and paddings as a template, and its runs of
    primitives packed into a copy of it, one pack_into call per run."""

    def __init__(self, layout, key):
        self._parts, self._off, self.runs = [], 0, []   # runs: (Struct, offset, path, a, b)
        self._message(layout, key, ())
        self._parts.append(b'\x00' * (-self._off % 4))
        self.template = HEADER + b''.join(self._parts)
        del self._parts, self._off

    def _put(self, data):
        self._parts.append(data)
        self._off += len(data)

    def _count(self, n):
        self._put(b'\x00' * (-self._off % 4) + struct.pack('<I', n))

    def _text(self, t):
        data = t.encode() + b'\x00'
        self._count(len(data))
        self._put(data)

    def _run(self, fmts, path, a, b):
        """values[path][a:b], primitives of formats `fmts`, at the current offset."""
        self._put(b'\x00' * (-self._off % struct.calcsize(fmts[0])))
        fmt, end = '<', self._off
        for f in fmts:
            size = struct.calcsize(f)
            fmt += 'x' * (-end % size) + f
            end += -end % size + size
        packer = struct.Struct(fmt)
        self.runs.append((packer, len(HEADER) + self._off, path, a, b))
        self._put(b'\x00' * packer.size)

    def _message(self, layout, key, path):
        shape, run = iter(key), []
        for i, (kind, f, _) in enumerate(layout + [('end', None, None)]):
            if kind == 'p':
                run.append(f)
                continue
            if run:
                self._run(run, path, i - len(run), i)
                run = []
            if kind == 's':
                self._text(next(shape))
            elif kind == 'qs':
                items = next(shape)
                self._count(len(items))
                for t in items:
                    self._text(t)
            elif kind == 'qm':
                items = next(shape)
                self._count(len(items))
                for k, item in enumerate(items):
                    self._message(f.layout, item, path + (i, k))
            elif kind == 'q':
                n = next(shape)
                self._count(n)
                if n:
                    self._run([f] * n, path + (i,), 0, n)

    def pack(self, values):
        buf = bytearray(self.template)
        for packer, offset, path, a, b in self.runs:
            v = values
            for step in path:
                v = v[step]
            packer.pack_into(buf, offset, *v[a:b])
        return bytes(buf)


def _getters(layout):
    """(kind, getter, extra) per field for Encoder.values: 'p' a primitive, 'a' a fixed array
    (its elements follow in the layout), 's' 'q' 'qs' as in the layout, 'qm' with its encoder."""
    out = []
    for kind, fmt, path in layout:
        if isinstance(path[-1], int):        # an element of a fixed array
            if path[-1] == 0:
                out.append(('a', operator.attrgetter('.'.join(path[:-1])), None))
            continue
        out.append((kind, operator.attrgetter('.'.join(path)), fmt if kind == 'qm' else None))
    return out
