"""Tolerant MCAP record walker for files without a valid summary (a recorder killed with -9, a
truncated copy, a damaged chunk). Independent of the `mcap` and `rosbags` libraries: it walks the
data section record by record, decompresses chunks, and stops at the first incomplete record.

`scan(path)` -> (schemas {id: (name, encoding, text)}, channels {id: (topic, schema id,
encoding, metadata)}, messages [(channel id, log time, data)], problems [str]).
"""
import struct
import zlib

import lz4.frame
import zstandard

MAGIC = b'\x89MCAP0\r\n'
OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE, OP_CHUNK, OP_DATA_END = 0x02, 0x03, 0x04, 0x05, \
    0x06, 0x0F


class _Buf:
    def __init__(self, data, pos=0):
        self.data, self.pos = data, pos

    def take(self, n):
        if self.pos + n > len(self.data):
            raise EOFError
        out = self.data[self.pos:self.pos + n]
        self.pos += n
        return out

    def u16(self):
        return struct.unpack('<H', self.take(2))[0]

    def u32(self):
        return struct.unpack('<I', self.take(4))[0]

    def u64(self):
        return struct.unpack('<Q', self.take(8))[0]

    def string(self):
        return bytes(self.take(self.u32())).decode('utf-8', 'replace')


def _decompress(compression, data, size):
    if compression == '':
        return data
    if compression == 'zstd':
        return zstandard.ZstdDecompressor().decompress(data, max_output_size=size)
    if compression == 'lz4':
        return lz4.frame.decompress(data)
    raise ValueError(f'unknown chunk compression {compression!r}')


def _records(data, schemas, channels, messages, problems, where, pos=0):
    """Walk records in `data` from `pos`; recurse into chunks."""
    buf = _Buf(data, pos)
    while buf.pos < len(data):
        start = buf.pos
        try:
            op = buf.take(1)[0]
            body = _Buf(buf.take(buf.u64()))
        except EOFError:
            problems.append(f'{where}: truncated record at byte {start} of {len(data)}')
            return
        if op in (OP_FOOTER, OP_DATA_END):
            return
        try:
            if op == OP_SCHEMA:
                sid = body.u16()
                schemas[sid] = (body.string(), body.string(), bytes(body.take(body.u32()))
                                .decode('utf-8', 'replace'))
            elif op == OP_CHANNEL:
                cid, sid = body.u16(), body.u16()
                topic, encoding = body.string(), body.string()
                meta_end = body.u32() + body.pos
                meta = {}
                while body.pos < meta_end:
                    key = body.string()
                    meta[key] = body.string()
                channels[cid] = (topic, sid, encoding, meta)
            elif op == OP_MESSAGE:
                cid, _seq, log_time, _pub = struct.unpack('<HIQQ', body.take(22))
                messages.append((cid, log_time, bytes(body.data[body.pos:])))
            elif op == OP_CHUNK:
                _t0, _t1, size, crc = struct.unpack('<QQQI', body.take(28))
                compression = body.string()
                inner = _decompress(compression, body.take(body.u64()), size)
                if crc and zlib.crc32(inner) != crc:
                    problems.append(f'{where}: chunk at byte {start} fails its CRC, skipped')
                    continue
                _records(inner, schemas, channels, messages, problems,
                         f'{where} (chunk at byte {start})')
        except (EOFError, ValueError, zstandard.ZstdError, RuntimeError) as err:
            problems.append(f'{where}: damaged record (opcode {op:#x}) at byte {start}'
                            f'{": " + str(err) if str(err) else ""}, skipped')


def scan(path):
    with open(path, 'rb') as f:
        data = f.read()
    schemas, channels, messages, problems = {}, {}, [], []
    if data[:8] != MAGIC:
        return schemas, channels, messages, [f'{path}: not an MCAP file (bad magic)']
    _records(memoryview(data), schemas, channels, messages, problems, path, pos=8)
    return schemas, channels, messages, problems
