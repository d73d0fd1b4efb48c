"""rosbag2 bag directory writer (no ROS; the MCAP files through bag/mcap_file.py): the recorder
node and the library loop feed it serialized CDR messages and their log times.

Layout: `<dir>/<dirname>_<i>.mcap` (one file, or several when split) and `<dir>/metadata.yaml`,
written on close. Each MCAP file: profile `ros2`, one `ros2msg` schema per type with its
dependencies, channels with `cdr` encoding and metadata `offered_qos_profiles` (v9 YAML) and
`topic_type_hash`, chunks with message indexes, the `rosbag2` metadata record, statistics.

Chunk policy (crash safety): a chunk is closed, written and flushed to the OS when it reaches
`chunk_size` bytes (768 KiB, rosbag2's default), when its owner calls `flush()` (the recorder does
every second of wall time, so an idle recorder flushes too), or, if `chunk_period` is set, when
a message arrives whose log time is that far past the chunk's first message. A `kill -9`
therefore loses only the open chunk. Messages in a chunk are written sorted by log time, so even
a reader without the indexes reads them in order.
Publish time = log time: no wall clock enters the file, two identical runs give identical payloads.
"""
import os

from . import metadata as bagmeta
from .mcap_file import McapFile
from .msgdefs import full_definition, type_hash
from .qos import profiles_yaml

LIBRARY = 'vessel_sim recorder (mcap-python)'
COMPRESSION = {'zstd': 'zstd', 'lz4': 'lz4', 'none': ''}   # option -> MCAP chunk compression
CHUNK_SIZE = 768 * 1024


class BagError(RuntimeError):
    """A bag cannot be written (unwritable directory, full disk...): one line for the user."""


def _oserror(action, path, err):
    return BagError(f'cannot {action} {path}: {err.strerror or err}')


class _File:
    """One MCAP file of the bag, with its open chunk."""

    def __init__(self, path, compression):
        self.path = path
        self.stats = bagmeta.FileStats(path)
        self.counts = {}
        self.stream = open(path, 'wb')
        self.mcap = McapFile(self.stream, compression, 'ros2', LIBRARY)
        self.schemas = {}
        self.channels = {}
        self.chunk = []            # (log time, arrival index, channel id, data)
        self.chunk_bytes = 0
        self.chunk_start = None    # log time of the open chunk's first message
        self.chunk_min = None      # and its earliest

    def add_topic(self, topic):
        schema = self.schemas.get(topic['type'])
        if schema is None:
            schema = self.mcap.register_schema(topic['type'], 'ros2msg',
                                               topic['definition'].encode('utf-8'))
            self.schemas[topic['type']] = schema
        self.channels[topic['name']] = self.mcap.register_channel(
            topic['name'], 'cdr', schema,
            {'offered_qos_profiles': profiles_yaml(topic['qos']),
             'topic_type_hash': topic['hash']})
        self.counts[topic['name']] = 0

    def add(self, name, t_ns, data):
        chunk = self.chunk
        if not chunk:
            self.chunk_start = self.chunk_min = t_ns
        elif t_ns < self.chunk_min:
            self.chunk_min = t_ns
        chunk.append((t_ns, len(chunk), self.channels[name], data))
        self.chunk_bytes += len(data) + 31      # + MCAP message record overhead
        self.counts[name] += 1

    def start(self):
        """The earliest log time written so far, the open chunk included (None: none)."""
        if self.chunk and (self.stats.start is None or self.chunk_min < self.stats.start):
            return self.chunk_min
        return self.stats.start

    def flush_chunk(self):
        chunk = self.chunk
        if not chunk:
            return
        chunk.sort()            # by log time, then arrival (the index is unique)
        self.stats.add(chunk[0][0])
        self.stats.add(chunk[-1][0])
        self.stats.count += len(chunk) - 2
        self.mcap.write_chunk(chunk)
        self.chunk, self.chunk_bytes, self.chunk_start, self.chunk_min = [], 0, None, None
        self.stream.flush()

    def size(self):
        return self.stream.tell()

    def finish(self, topics):
        self.flush_chunk()
        meta = bagmeta.bag_metadata(topics, self.counts, [self.stats])
        self.mcap.add_metadata('rosbag2', {'serialized_metadata': bagmeta.dump(meta)})
        self.mcap.finish()
        self.stream.close()


class BagWriter:
    """Write a rosbag2 MCAP bag directory. All errors are raised as BagError (one line)."""

    def __init__(self, bag_dir, compression='zstd', chunk_size=CHUNK_SIZE, chunk_period=0.0,
                 split_size=0, split_duration=0.0):
        if compression not in COMPRESSION:
            raise ValueError(f'compression must be one of {", ".join(COMPRESSION)}')
        if not chunk_period >= 0.0:
            raise ValueError('chunk_period must be >= 0 s of sim time (0: no bound)')
        self.dir = os.path.abspath(bag_dir)
        self.name = os.path.basename(self.dir.rstrip('/'))
        self.compression = COMPRESSION[compression]
        self.chunk_size = int(chunk_size)
        self.chunk_period_ns = int(chunk_period * 1e9)
        self.split_size = int(split_size)
        self.split_duration_ns = int(split_duration * 1e9)
        self.topics = []              # dicts: name, type, qos, hash, definition
        self.by_name = {}
        self.files = []
        self.closed = False
        self._make_dir()
        self._open_file()

    def _make_dir(self):
        try:
            if os.path.isdir(self.dir) and os.listdir(self.dir):
                raise BagError(f'output directory {self.dir} exists and is not empty')
            os.makedirs(self.dir, exist_ok=True)
        except OSError as err:
            raise _oserror('create bag directory', self.dir, err) from None

    def _open_file(self):
        path = os.path.join(self.dir, f'{self.name}_{len(self.files)}.mcap')
        try:
            f = _File(path, self.compression)
            for topic in self.topics:
                f.add_topic(topic)
        except OSError as err:
            raise _oserror('write', path, err) from None
        self.files.append(f)

    @property
    def current(self):
        return self.files[-1]

    def add_topic(self, name, type_name, qos_profiles=()):
        """Register a topic (type 'pkg/msg/Type'); its schema comes from the installed .msg."""
        if name in self.by_name:
            return
        topic = {'name': name, 'type': type_name, 'qos': list(qos_profiles),
                 'hash': type_hash(type_name), 'definition': full_definition(type_name)}
        self.topics.append(topic)
        self.by_name[name] = topic
        try:
            self.current.add_topic(topic)
        except OSError as err:
            raise _oserror('write', self.current.path, err) from None

    def write(self, name, t_ns, data):
        f = self.files[-1]
        try:
            split = (self.split_size or self.split_duration_ns) and self._split_due(f, t_ns)
            if f.chunk and (split or f.chunk_bytes >= self.chunk_size or self.chunk_period_ns
                            and t_ns >= f.chunk_start + self.chunk_period_ns):
                f.flush_chunk()
                if split:
                    f.finish(self.topics)
                    self._open_file()
                    f = self.current
            f.add(name, t_ns, data)
        except OSError as err:
            raise _oserror('write', f.path, err) from None

    def flush(self):
        """Close and write the open chunk now (the recorder's wall-clock flush)."""
        f = self.current
        try:
            f.flush_chunk()
        except OSError as err:
            raise _oserror('write', f.path, err) from None

    def _split_due(self, f, t_ns):
        if self.split_size and f.size() + f.chunk_bytes >= self.split_size:
            return True
        start = f.start()
        return bool(self.split_duration_ns and start is not None
                    and t_ns - start >= self.split_duration_ns)

    def close(self):
        """Finish the last file and write metadata.yaml; returns the bag directory."""
        if self.closed:
            return self.dir
        self.closed = True
        f = self.current
        try:
            f.finish(self.topics)
            counts = {}
            for each in self.files:
                for name, n in each.counts.items():
                    counts[name] = counts.get(name, 0) + n
            meta = bagmeta.bag_metadata(self.topics, counts, [x.stats for x in self.files])
            bagmeta.write_metadata_yaml(self.dir, meta)
        except OSError as err:
            raise _oserror('finish', f.path, err) from None
        return self.dir
