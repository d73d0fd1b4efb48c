"""Where the numeric fields of a serialized ROS 2 message lie, from the message type's definition
(no ROS): the layer under `columns.py`.

CDR as rmw_fastrtps writes it: a 4-byte encapsulation header (CDR, little endian), then the
payload, in which every primitive is aligned to its size and every string or sequence length
(uint32) to 4, counted from the payload's start; nested messages add no alignment of their own.
So a message's layout depends only on its length and on the lengths of its strings and
sequences. `Walker(fielddefs, type_name)` compiles two functions from the definition (rosbags'
parsed `fielddefs`, built from the bag's own schema text):

    walker.key(data)     -> (len(data), the encapsulation's byte order, each string and sequence
                            length in order): equal keys, identical layouts. This runs for every
                            message and reads nothing else.
    walker.leaves(data)  -> [(name, numpy dtype, byte offset in data)] of every numeric leaf, named
                            as read_series names them ('orientation.x', 'orientation_covariance.3',
                            'status.0.level'), and (name, 'c', float64 bytes) for the type's
                            numeric constants; strings are skipped. Once per new key.

Types follow rosbags' decoder (`byte` is int8, `char` uint8), so values equal what it decodes.
"""
import struct

import numpy as np
from rosbags.interfaces import Nodetype
from rosbags.typesys import Stores, get_typestore, get_types_from_idl, get_types_from_msg

from . import msgdefs

DTYPES = {'bool': '?', 'byte': 'i1', 'char': 'u1', 'int8': 'i1', 'uint8': 'u1', 'int16': '<i2',
          'uint16': '<u2', 'int32': '<i4', 'uint32': '<u4', 'int64': '<i8', 'uint64': '<u8',
          'float32': '<f4', 'float64': '<f8'}
SIZE = {code: np.dtype(code).itemsize for code in DTYPES.values()}
CDR_LE = (b'\x00\x01', b'\x00\x03')     # CDR and PL_CDR, little endian (XCDR1)


class LayoutError(ValueError):
    """A definition this decoder cannot lay out, or a message that does not fit its type."""


def typestore(type_name, definition, encoding):
    """A rosbags typestore holding `type_name` and its dependencies: from the bag's schema text,
    else from the installed .msg files, else Jazzy's stock types."""
    if not definition:                 # bag without schema text: use the installed .msg
        try:
            definition, encoding = msgdefs.full_definition(type_name), 'ros2msg'
        except msgdefs.DefinitionNotFound:
            return get_typestore(Stores.ROS2_JAZZY)
    store = get_typestore(Stores.EMPTY)
    store.register(get_types_from_idl(definition) if encoding == 'ros2idl'
                   else get_types_from_msg(definition, type_name))
    return store


def _ops(fielddefs, type_name, prefix=''):
    """The type's fields depth first as ops: ('p', dtype, name) a primitive, ('a', dtype, n,
    name) a fixed array of them, ('s',) a string, ('q', dtype, name) a sequence of primitives,
    ('qs',) of strings, ('qm', ops, name) of messages (ops named relative to an element), then
    ('c', float64 bytes, name) for each numeric constant of the type (rosbags' message objects
    carry them as fields, so read_series has always listed them)."""
    if type_name not in fielddefs:
        raise LayoutError(f'{prefix.rstrip(".") or "message"}: type {type_name} is not in the '
                          'definition')
    consts, fields = fielddefs[type_name]
    out = []
    for name, (node, detail) in fields:
        here = prefix + name
        if node == Nodetype.NAME:
            out += _ops(fielddefs, detail, here + '.')
        elif node == Nodetype.BASE:
            out.append(('s',) if detail[0] == 'string' else ('p', _dtype(detail[0], here), here))
        elif node == Nodetype.ARRAY:
            (sub, sub_detail), count = detail
            if sub == Nodetype.NAME:
                for i in range(count):
                    out += _ops(fielddefs, sub_detail, f'{here}.{i}.')
            elif sub_detail[0] == 'string':
                out += [('s',)] * count
            else:
                out.append(('a', _dtype(sub_detail[0], here), count, here))
        elif node == Nodetype.SEQUENCE:
            sub, sub_detail = detail[0]
            if sub == Nodetype.NAME:
                out.append(('qm', _ops(fielddefs, sub_detail), here))
            elif sub_detail[0] == 'string':
                out.append(('qs',))
            else:
                out.append(('q', _dtype(sub_detail[0], here), here))
        else:
            raise LayoutError(f'{type_name}.{name}: field kind {node} not supported')
    out += [('c', np.float64(float(value)).tobytes(), prefix + name)
            for name, _, value in consts if isinstance(value, (bool, int, float))]
    return out


def _dtype(base, field):
    if base not in DTYPES:
        raise LayoutError(f'{field}: type {base} not supported (allowed: string, '
                          + ', '.join(DTYPES) + ')')
    return DTYPES[base]


class _Source:
    """Python source of a walker, one line at a time, with the constant tables it names."""

    def __init__(self, leaves):
        self.leaves = leaves
        self.lines = []
        self.tables = {}
        self.depth = 0

    def line(self, indent, text):
        self.lines.append('    ' * indent + text)

    def table(self, values):
        name = f'T{len(self.tables)}'
        self.tables[name] = values
        return name


def _run_advance(dtypes_counts):
    """For a run of primitives, the advance of the position per start offset modulo 8."""
    out = []
    for start in range(8):
        pos = start
        for dtype, count in dtypes_counts:
            size = SIZE[dtype]
            pos += -pos % size + size * count
        out.append(pos - start)
    return tuple(out)


def _emit(src, ops, indent, prefix):
    """Append the walk of `ops` at position `p` (payload offset) to src; `prefix` is the f-string
    text that names the leaves (with the loop indices of enclosing sequences)."""
    run = []            # key mode: the primitives since the last string or sequence

    def end_run():
        if run:
            src.line(indent, f'p += {src.table(_run_advance(run))}[p & 7]')
            run.clear()

    def align(ind, size):
        if size > 1:
            src.line(ind, f'p = (p + {size - 1}) & -{size}')

    def length(ind, var, sequence):
        align(ind, 4)
        src.line(ind, f'{var} = U(d, p + 4)[0]')
        if sequence:       # a damaged count must not make a walk of billions of elements
            src.line(ind, f'if {var} > len(d):')
            src.line(ind + 1, "raise LayoutError(f'sequence length {" + var + "} at byte {p} "
                              "exceeds the message')")
        src.line(ind, 'p += 4')
        src.line(ind, f'k.append({var})')

    def string(ind):
        length(ind, 'n', False)
        src.line(ind, 'p += n')

    for op in ops:
        kind = op[0]
        if kind == 'c':
            if src.leaves:
                src.line(indent, f"out.append((f'{prefix}{op[2]}', 'c', {src.table(op[1])}))")
        elif kind in ('p', 'a'):
            dtype, count, name = (op[1], 1, op[2]) if kind == 'p' else op[1:]
            if not src.leaves:
                run.append((dtype, count))
                continue
            size = SIZE[dtype]
            align(indent, size)
            if kind == 'p':
                src.line(indent, f"out.append((f'{prefix}{name}', '{dtype}', p + 4))")
            else:
                src.line(indent, f"out.extend((f'{prefix}{name}.{{j}}', '{dtype}', "
                                 f"p + 4 + {size} * j) for j in range({count}))")
            src.line(indent, f'p += {size * count}')
        else:
            end_run()
            if kind == 's':
                string(indent)
            elif kind == 'q':
                dtype, name = op[1:]
                size = SIZE[dtype]
                length(indent, 'n', True)
                src.line(indent, 'if n:')
                align(indent + 1, size)
                if src.leaves:
                    src.line(indent + 1, f"out.extend((f'{prefix}{name}.{{j}}', '{dtype}', "
                                         f"p + 4 + {size} * j) for j in range(n))")
                src.line(indent + 1, f'p += {size} * n')
            else:
                src.depth += 1
                i = f'i{src.depth}'
                length(indent, f'n{i}', True)
                src.line(indent, f'for {i} in range(n{i}):')
                if kind == 'qs':
                    string(indent + 1)
                else:
                    _emit(src, op[1], indent + 1, f'{prefix}{op[2]}.{{{i}}}.')
                src.depth -= 1
    end_run()


class Walker:
    """The compiled key and leaves functions of one message type (see the module's text)."""

    def __init__(self, fielddefs, type_name):
        self.type_name = type_name
        self.ops = _ops(fielddefs, type_name)
        self.key = self._compile(leaves=False)
        self._leaves = self._compile(leaves=True)

    def _compile(self, leaves):
        src = _Source(leaves)
        _emit(src, self.ops, 1, '')
        head = ['def walk(d):', '    p = 0', '    k = [len(d), d[1]]']     # d[1]: byte order
        if leaves:
            head.append('    out = []')
        tail = ['    return out, p' if leaves else '    return tuple(k)']
        namespace = {'U': struct.Struct('<I').unpack_from, 'LayoutError': LayoutError,
                     **src.tables}
        exec('\n'.join(head + src.lines + tail), namespace)   # noqa: S102 - our own source
        return namespace['walk']

    def leaves(self, data):
        """[(name, dtype, offset)] of the message's numeric leaves; LayoutError if the message
        is not CDR little endian or shorter than its type's layout."""
        if bytes(data[:2]) not in CDR_LE:
            raise LayoutError(f'{self.type_name}: encapsulation {bytes(data[:4]).hex()} is not '
                              'CDR little endian')
        try:
            out, end = self._leaves(data)
        except struct.error:
            end = len(data)
        if end + 4 > len(data):
            raise LayoutError(f'{self.type_name}: a message of {len(data)} bytes is shorter than '
                              'its layout')
        return out
