"""One MCAP file written chunk by chunk, each chunk's message records packed in one pass (no ROS).

The file is what mcap's own `Writer` (mcap 1.6, chunked, every index, statistics and summary
offsets, CRCs of chunks and summary) writes for the same calls, byte for byte: the schema and
channel records registered since the last chunk open the next chunk, each chunk is followed by
its message indexes (channels in the order of their first message in it), the summary repeats
the schemas and channels and holds the statistics, the chunk and metadata indexes and the
summary offsets. mcap's Writer builds every message as a record object through a byte stream,
about 15 us a message in Python; here a chunk's records are one struct pack each and a join,
and the file-level records (a few per chunk) still come from mcap's record classes.
"""
import struct
import zlib

from mcap.data_stream import RecordBuilder
from mcap.opcode import Opcode
from mcap.records import (Channel, Chunk, ChunkIndex, DataEnd, Footer, Header, Metadata,
                          MetadataIndex, Schema, Statistics, SummaryOffset)
from mcap.writer import MCAP0_MAGIC

# opcode, record length, channel id, sequence, log time, publish time; then the data
_MESSAGE = struct.Struct('<BQHIQQ')
_MESSAGE_INDEX = struct.Struct('<BQHI')     # opcode, record length, channel id, entries length


def _compressor(compression):
    if compression == 'zstd':
        import zstandard
        return zstandard.compress
    if compression == 'lz4':
        import lz4.frame
        return lz4.frame.compress
    return None


class McapFile:
    """`compression`: 'zstd', 'lz4' or '' (none)."""

    def __init__(self, stream, compression, profile, library):
        self.stream = stream
        self.compression = compression
        self._compress = _compressor(compression)
        self.schemas, self.channels = [], []
        self._pending = []          # schema and channel records that open the next chunk
        self._chunk_indexes, self._metadata_indexes = [], []
        self._counts = {}           # channel id -> messages, in the order of their first
        self._messages = self._chunks = 0
        self._start = self._end = 0
        stream.write(MCAP0_MAGIC)
        self._write_record(Header(profile, library))

    def _write_record(self, record):
        b = RecordBuilder()
        record.write(b)
        data = b.end()
        self.stream.write(data)
        return data

    def _pend(self, record):
        b = RecordBuilder()
        record.write(b)
        self._pending.append(b.end())

    def register_schema(self, name, encoding, data):
        schema = Schema(id=len(self.schemas) + 1, data=data, encoding=encoding, name=name)
        self.schemas.append(schema)
        self._pend(schema)
        return schema.id

    def register_channel(self, topic, message_encoding, schema_id, metadata):
        channel = Channel(id=len(self.channels) + 1, topic=topic,
                          message_encoding=message_encoding, schema_id=schema_id,
                          metadata=metadata)
        self.channels.append(channel)
        self._pend(channel)
        return channel.id

    def write_chunk(self, messages):
        """One chunk of `messages`: (log time, any, channel id, data), sorted by log time
        (publish time = log time, sequence 0)."""
        if not messages:
            return
        parts, self._pending = self._pending, []
        offset = sum(map(len, parts))
        index = {}                  # channel id -> [log time, offset, ...]
        pack = _MESSAGE.pack
        for t_ns, _, channel, data in messages:
            entries = index.get(channel)
            if entries is None:
                entries = index[channel] = []
            entries += (t_ns, offset)
            size = len(data)
            parts.append(pack(Opcode.MESSAGE, 22 + size, channel, 0, t_ns, t_ns))
            parts.append(data)
            offset += 31 + size
        start, end = messages[0][0], messages[-1][0]
        if self._messages == 0:
            self._start = start
        self._start, self._end = min(self._start, start), max(self._end, end)
        self._messages += len(messages)
        self._chunks += 1
        for channel, entries in index.items():
            self._counts[channel] = self._counts.get(channel, 0) + len(entries) // 2
        raw = b''.join(parts)
        data = raw if self._compress is None else self._compress(raw)
        chunk_start = self.stream.tell()
        record = self._write_record(Chunk(
            compression=self.compression, data=data, message_start_time=start,
            message_end_time=end, uncompressed_crc=zlib.crc32(raw), uncompressed_size=len(raw)))
        index_start, offsets, records = chunk_start + len(record), {}, []
        position = index_start
        for channel, entries in index.items():
            offsets[channel] = position
            size = 8 * len(entries)
            records.append(_MESSAGE_INDEX.pack(Opcode.MESSAGE_INDEX, 6 + size, channel, size))
            records.append(struct.pack(f'<{len(entries)}Q', *entries))
            position += 15 + size
        self.stream.write(b''.join(records))
        self._chunk_indexes.append(ChunkIndex(
            message_start_time=start, message_end_time=end, chunk_start_offset=chunk_start,
            chunk_length=len(record), message_index_offsets=offsets,
            message_index_length=position - index_start, compression=self.compression,
            compressed_size=len(data), uncompressed_size=len(raw)))

    def add_metadata(self, name, data):
        offset = self.stream.tell()
        record = self._write_record(Metadata(name=name, metadata=data))
        self._metadata_indexes.append(MetadataIndex(offset=offset, length=len(record),
                                                    name=name))

    def finish(self):
        """The data end, the summary and the footer (the stream stays open)."""
        self._write_record(DataEnd(0))
        summary_start = self.stream.tell()
        b = RecordBuilder()
        offsets = []
        statistics = Statistics(
            attachment_count=0, channel_count=len(self.channels),
            channel_message_counts=self._counts, chunk_count=self._chunks,
            message_count=self._messages, metadata_count=len(self._metadata_indexes),
            message_start_time=self._start, message_end_time=self._end,
            schema_count=len(self.schemas))
        for opcode, records in ((Opcode.SCHEMA, self.schemas), (Opcode.CHANNEL, self.channels),
                                (Opcode.STATISTICS, [statistics]),
                                (Opcode.CHUNK_INDEX, self._chunk_indexes),
                                (Opcode.ATTACHMENT_INDEX, []),
                                (Opcode.METADATA_INDEX, self._metadata_indexes)):
            group_start = b.count
            for record in records:
                record.write(b)
            offsets.append(SummaryOffset(group_opcode=opcode,
                                         group_start=summary_start + group_start,
                                         group_length=b.count - group_start))
        summary_offset_start = summary_start + b.count
        for offset in offsets:
            offset.write(b)
        summary = b.end()
        crc = zlib.crc32(struct.pack('<BQQQ', Opcode.FOOTER, 20, summary_start,
                                     summary_offset_start), zlib.crc32(summary))
        self.stream.write(summary)
        self._write_record(Footer(summary_start=summary_start,
                                  summary_offset_start=summary_offset_start, summary_crc=crc))
        self.stream.write(MCAP0_MAGIC)
