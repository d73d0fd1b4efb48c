"""A message inside one process: its encoder's flat values (runtime/cdr.py), encoded to CDR
only where it leaves the process (a bag, DDS), and made into a message object only for a reader
in the same process. No rclpy.

    out = Encoded(encoder(Imu), values)      # or Encoded.of(msg) for a message object
    out.data                                 # the CDR bytes, encoded once
    out.message()                            # a new Imu equal to what a DDS reader decodes

A reader gets what it would decode from the wire: float32 fields rounded to float32, fixed arrays
as numpy arrays, numeric sequences as array.array; and its own object, as each DDS subscription
deserializes its own copy. Objects are built into the message class's slots directly (the
generated setters' checks cost more than the values).
"""
import array
import functools
import re
import struct

import numpy as np

from .cdr import PRIMITIVES, encoder, message_class

_ARRAY = re.compile(r'^(\w+)\[(\d+)\]$')
_SEQUENCE = re.compile(r'^sequence<([\w/]+)(?:, \d+)?>$')
_F32 = struct.Struct('<f')
_DTYPES = {'f': np.float32, 'd': np.float64, 'b': np.int8, 'B': np.uint8, 'h': np.int16,
           'H': np.uint16, 'i': np.int32, 'I': np.uint32, 'q': np.int64, 'Q': np.uint64,
           '?': np.bool_}


def _f32(v):
    return _F32.unpack(_F32.pack(v))[0]


def _bytes_of(v):
    return v if isinstance(v, bytes) else bytes([v])


class Encoded:
    """A message as flat values; `data` and `message()` are made on demand."""
    __slots__ = ('encoder', 'values', '_data')

    def __init__(self, enc, values):
        self.encoder, self.values, self._data = enc, values, None

    @classmethod
    def of(cls, msg, msg_class=None):
        """A message object's values; `msg_class` for another object with its fields (a message
        decoded by rosbags, bag/series.py Decoder)."""
        enc = encoder(msg_class or type(msg))
        return cls(enc, enc.values(msg))

    @property
    def data(self):
        if self._data is None:
            self._data = self.encoder.encode(self.values)
        return self._data

    def message(self):
        return builder(self.encoder.msg_class).build(self.values, 0)[0]


class _Builder:
    """Values (in the encoder's order) -> a message object of `cls`, by a function generated
    once per class with the nested messages inlined (a message is built in one call)."""

    def __init__(self, cls):
        self.cls = cls
        self.names = {'np': np, 'array': array, 'bytes_of': _bytes_of, 'f32': _f32}
        lines = ['def build(v, i):']
        out = self._emit(cls, lines, [0])
        lines.append(f'    return {out}, i')
        exec('\n'.join(lines), self.names)         # noqa: S102 (our own generated code)
        self.build = self.names['build']

    def _name(self, value):
        key = f'k{len(self.names)}'
        self.names[key] = value
        return key

    def _emit(self, cls, lines, counter):
        """Append the statements building one `cls` object; returns its variable name."""
        counter[0] += 1
        var = f'o{counter[0]}'
        pad = '    '
        lines.append(f'{pad}{var} = {self._name(cls)}.__new__({self._name(cls)})')
        lines.append(f'{pad}{var}._check_fields = {cls()._check_fields!r}')
        for name, kind in cls.get_fields_and_field_types().items():
            slot = f'{var}._{name}'
            if kind in PRIMITIVES or kind == 'string':
                cast = {'f': 'f32', 'd': 'float', '?': 'bool', 'c': 'bytes_of'}.get(
                    PRIMITIVES.get(kind), 'str' if kind == 'string' else 'int')
                lines.append(f'{pad}{slot} = {cast}(v[i]); i += 1')
            elif (m := _ARRAY.match(kind)) and m.group(1) in PRIMITIVES:
                n, dtype = int(m.group(2)), self._name(_DTYPES[PRIMITIVES[m.group(1)]])
                lines.append(f'{pad}{slot} = np.array(v[i:i + {n}], dtype={dtype}); i += {n}')
            elif (m := _SEQUENCE.match(kind)):
                item = m.group(1)
                fmt = PRIMITIVES.get(item)
                if fmt == 'f':
                    lines.append(f"{pad}{slot} = array.array('f', [f32(x) for x in v[i]]); "
                                 'i += 1')
                elif fmt is not None and fmt in 'dbBhHiIqQ':
                    lines.append(f"{pad}{slot} = array.array('{fmt}', v[i]); i += 1")
                elif fmt is not None or item == 'string':
                    cast = {'?': 'bool', 'c': 'bytes_of'}.get(fmt, 'str')
                    lines.append(f'{pad}{slot} = [{cast}(x) for x in v[i]]; i += 1')
                else:
                    sub = self._name(builder(message_class(item)).build)
                    lines.append(f'{pad}{slot} = [{sub}(x, 0)[0] for x in v[i]]; i += 1')
            elif '/' in kind:
                sub = self._emit(message_class(kind), lines, counter)
                lines.append(f'{pad}{slot} = {sub}')
            else:
                raise ValueError(f'{cls.__name__}.{name}: field type {kind} not supported')
        return var


@functools.lru_cache(maxsize=None)
def builder(msg_class):
    return _Builder(msg_class)
