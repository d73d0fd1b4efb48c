"""The bag writer's files against the rosbag2 MCAP conventions (what Jazzy's rosbag2_storage_mcap
writes and `ros2 bag play` reads), read with the `rosbags` library (the writer uses `mcap`), plus
a raw record walk written here for what rosbags does not expose (header profile, metadata
records, publish times)."""
import os
import struct
import zlib

import numpy as np
import pytest
import yaml
from rosbags.rosbag2 import Reader
from rosbags.rosbag2.storage_mcap import McapReader
from rosbags.typesys import Stores, get_typestore, get_types_from_msg

from vessel_sim.bag import msgdefs
from vessel_sim.bag.reader import Bag, BagReadError
from vessel_sim.bag.series import read_series
from vessel_sim.bag.writer import BagError, BagWriter

JAZZY = get_typestore(Stores.ROS2_JAZZY)
TOPICS = {'/rov/imu/data': 'sensor_msgs/msg/Imu', '/rov/odom': 'nav_msgs/msg/Odometry',
          '/clock': 'rosgraph_msgs/msg/Clock', '/rov/depth_raw': 'std_msgs/msg/Float64'}
QOS = {'history': 'keep_last', 'depth': 10, 'reliability': 'best_effort',
       'durability': 'transient_local', 'deadline': (0, 0), 'lifespan': (0, 0),
       'liveliness': 'automatic', 'liveliness_lease_duration': (0, 0),
       'avoid_ros_namespace_conventions': False}


def stamp(t_ns):
    return JAZZY.types['builtin_interfaces/msg/Time'](sec=t_ns // 10**9, nanosec=t_ns % 10**9)


def imu(t_ns, k):
    T = JAZZY.types
    v = T['geometry_msgs/msg/Vector3']
    msg = T['sensor_msgs/msg/Imu'](
        header=T['std_msgs/msg/Header'](stamp=stamp(t_ns), frame_id='imu_link'),
        orientation=T['geometry_msgs/msg/Quaternion'](x=0.0, y=0.0, z=0.0, w=1.0),
        orientation_covariance=np.zeros(9), angular_velocity=v(x=0.01 * k, y=0.0, z=0.0),
        angular_velocity_covariance=np.zeros(9),
        linear_acceleration=v(x=0.0, y=0.0, z=9.81), linear_acceleration_covariance=np.zeros(9))
    return JAZZY.serialize_cdr(msg, 'sensor_msgs/msg/Imu')


def clock(t_ns):
    msg = JAZZY.types['rosgraph_msgs/msg/Clock'](clock=stamp(t_ns))
    return JAZZY.serialize_cdr(msg, 'rosgraph_msgs/msg/Clock')


def depth_raw(value):
    return JAZZY.serialize_cdr(JAZZY.types['std_msgs/msg/Float64'](data=value),
                               'std_msgs/msg/Float64')


def write_run(bag_dir, seconds=3.0, dt_ns=10_000_000, **kw):
    """A plant-like stream: per step the IMU sample, a headerless value, then /clock.
    Returns the (topic, log time) list in write order."""
    w = BagWriter(bag_dir, **kw)
    w.add_topic('/rov/imu/data', TOPICS['/rov/imu/data'], [QOS])
    w.add_topic('/clock', TOPICS['/clock'])
    w.add_topic('/rov/depth_raw', TOPICS['/rov/depth_raw'])
    written = []
    for k in range(int(seconds * 1e9 / dt_ns)):
        t = k * dt_ns
        for topic, data in (('/rov/imu/data', imu(t, k)), ('/rov/depth_raw', depth_raw(k)),
                            ('/clock', clock(t))):
            w.write(topic, t, data)
            written.append((topic, t))
    w.close()
    return written


def raw_records(data, pos=8):
    """Top-level MCAP records (opcode, body) of a file's bytes."""
    while pos + 9 <= len(data):
        op = data[pos]
        (n,) = struct.unpack_from('<Q', data, pos + 1)
        yield op, data[pos + 9:pos + 9 + n]
        pos += 9 + n


def mcap_string(body, pos):
    (n,) = struct.unpack_from('<I', body, pos)
    return body[pos + 4:pos + 4 + n].decode(), pos + 4 + n


@pytest.fixture(scope='module')
def bag(tmp_path_factory):
    path = tmp_path_factory.mktemp('fmt') / 'bag'
    written = write_run(str(path), chunk_size=40_000)       # several chunks
    return path, written


def test_header_profile_and_rosbag2_metadata_record(bag):
    path, written = bag
    data = (path / 'bag_0.mcap').read_bytes()
    assert data[:8] == b'\x89MCAP0\r\n' and data[-8:] == b'\x89MCAP0\r\n'
    records = list(raw_records(data))
    assert records[0][0] == 0x01
    profile, _ = mcap_string(records[0][1], 0)
    assert profile == 'ros2'
    metas = [body for op, body in records if op == 0x0C]
    assert len(metas) == 1
    name, pos = mcap_string(metas[0], 0)
    assert name == 'rosbag2'
    pos += 4
    key, pos = mcap_string(metas[0], pos)
    value, _ = mcap_string(metas[0], pos)
    assert key == 'serialized_metadata'
    meta = yaml.safe_load(value)
    assert meta['version'] == 9 and meta['storage_identifier'] == 'mcap'
    assert meta['message_count'] == len(written)
    assert {t['topic_metadata']['name'] for t in meta['topics_with_message_count']} == \
        {'/rov/imu/data', '/clock', '/rov/depth_raw'}


def test_schemas_are_the_installed_msg_files_with_dependencies(bag):
    path, _ = bag
    reader = McapReader(path / 'bag_0.mcap')
    reader.open()
    assert {s.name for s in reader.schemas.values()} == \
        {'sensor_msgs/msg/Imu', 'rosgraph_msgs/msg/Clock', 'std_msgs/msg/Float64'}
    for schema in reader.schemas.values():
        assert schema.encoding == 'ros2msg'
        blocks = schema.data.split('\n' + '=' * 80 + '\n')
        pkg, _, name = schema.name.split('/')
        share = msgdefs.interface_file(schema.name, 'msg')
        assert share.endswith(f'share/{pkg}/msg/{name}.msg')
        with open(share) as f:
            assert blocks[0] == f.read()
        dep_names = []
        for block in blocks[1:]:
            header, _, text = block.partition('\n')
            assert header.startswith('MSG: ')
            dep = header[5:]
            assert dep.count('/') == 1           # MSG: pkg/Type
            with open(msgdefs.interface_file(dep, 'msg')) as f:
                assert text == f.read()
            dep_names.append(dep)
        assert len(dep_names) == len(set(dep_names))
        # the definition is complete: rosbags parses it into the same fields as its Jazzy store
        types = get_types_from_msg(schema.data, schema.name)
        for typename, (_consts, fields) in types.items():
            assert [f[0] for f in fields] == [f[0] for f in JAZZY.fielddefs[typename][1]], \
                typename
    imu_deps = [b.partition('\n')[0][5:] for b in
                next(s for s in reader.schemas.values() if s.name.endswith('Imu'))
                .data.split('\n' + '=' * 80 + '\n')[1:]]
    assert set(imu_deps) == {'std_msgs/Header', 'builtin_interfaces/Time',
                             'geometry_msgs/Quaternion', 'geometry_msgs/Vector3'}
    reader.close()


def test_channels_cdr_qos_and_type_hash(bag):
    path, _ = bag
    reader = McapReader(path / 'bag_0.mcap')
    reader.open()
    for conn in reader.connections:
        assert conn.ext.serialization_format == 'cdr'
    from vessel_sim.bag.reader import channel_metadata
    for channel in reader.channels.values():
        meta = channel_metadata(channel.metadata)
        assert set(meta) == {'offered_qos_profiles', 'topic_type_hash'}
        # the hash from the installed type description equals rosbags' own RIHS01 computation
        assert meta['topic_type_hash'] == JAZZY.hash_rihs01(channel.schema)
    imu_conn = next(c for c in reader.connections if c.topic == '/rov/imu/data')
    (qos,) = imu_conn.ext.offered_qos_profiles
    assert qos.reliability.name == 'BEST_EFFORT' and qos.durability.name == 'TRANSIENT_LOCAL'
    assert qos.depth == 10 and qos.history.name == 'KEEP_LAST'
    imu_meta = channel_metadata(reader.channels[imu_conn.id].metadata)
    assert 'reliability: best_effort' in imu_meta['offered_qos_profiles']   # v9 string enums
    clock_conn = next(c for c in reader.connections if c.topic == '/clock')
    # no offers known: an empty YAML list (rosbag2 rejects an empty string)
    assert channel_metadata(reader.channels[clock_conn.id].metadata)[
        'offered_qos_profiles'] == '[]'
    assert clock_conn.ext.offered_qos_profiles == []
    reader.close()


def test_statistics_chunk_and_message_indexes(bag):
    path, written = bag
    reader = McapReader(path / 'bag_0.mcap')
    reader.open()
    stats = reader.statistics
    assert stats.message_count == len(written)
    assert stats.chunk_count == len(reader.chunks) >= 3
    by_topic = {c.topic: c.id for c in reader.connections}
    for topic, cid in by_topic.items():
        assert stats.channel_message_counts[cid] == sum(1 for t, _ in written if t == topic)
    # message index records cover every message of every chunk
    assert sum(sum(c.channel_count.values()) for c in reader.chunks) == len(written)
    # a chunk closes at its size (uncompressed, with the records' overheads and the schemas
    # of the first use of a channel)
    sizes = [c.uncompressed_size for c in reader.chunks]
    assert all(40_000 <= n < 50_000 for n in sizes[:-1]) and sizes[-1] < 50_000
    reader.close()


def test_chunks_close_at_a_sim_time_period_when_given_and_on_flush(tmp_path):
    write_run(str(tmp_path / 'p'), seconds=3.0, chunk_period=0.5)
    reader = McapReader(tmp_path / 'p' / 'p_0.mcap')
    reader.open()
    spans = [c.message_end_time - c.message_start_time for c in reader.chunks]
    reader.close()
    assert len(spans) == 6 and max(spans) < 500_000_000
    w = BagWriter(str(tmp_path / 'f'))
    w.add_topic('/clock', TOPICS['/clock'])
    for k in range(5):
        w.write('/clock', k * 10_000_000, clock(k * 10_000_000))
        w.flush()                     # the recorder's wall-clock flush: a chunk each time
    w.close()
    reader = McapReader(tmp_path / 'f' / 'f_0.mcap')
    reader.open()
    assert len(reader.chunks) == 5
    reader.close()


def test_log_time_is_sim_time_and_publish_time_equals_it(tmp_path):
    written = write_run(str(tmp_path / 'b'), seconds=1.5, compression='none')
    logged = []
    data = (tmp_path / 'b' / 'b_0.mcap').read_bytes()
    for op, body in raw_records(data):
        if op != 0x06:
            continue
        _, _, size, crc = struct.unpack_from('<QQQI', body, 0)
        compression, pos = mcap_string(body, 28)
        assert compression == ''
        inner = body[pos + 8:]
        assert len(inner) == size and zlib.crc32(inner) == crc
        for iop, ibody in raw_records(inner, 0):
            if iop == 0x05:
                _cid, seq, log_time, publish_time = struct.unpack_from('<HIQQ', ibody, 0)
                assert publish_time == log_time and seq == 0
                logged.append(log_time)
    assert sorted(logged) == sorted(t for _, t in written)
    series = read_series(str(tmp_path / 'b'))
    imu_t = series['/rov/imu/data']['t']
    np.testing.assert_allclose(imu_t, np.arange(150) * 0.01, atol=1e-12)
    np.testing.assert_allclose(series['/rov/imu/data']['angular_velocity.x'],
                               np.arange(150) * 0.01)
    np.testing.assert_array_equal(series['/rov/depth_raw']['data'], np.arange(150.0))


def test_metadata_yaml_opens_with_rosbags_reader(bag):
    path, written = bag
    with Reader(path) as reader:
        assert reader.message_count == len(written)
        assert {c.topic for c in reader.connections} == {'/rov/imu/data', '/clock',
                                                         '/rov/depth_raw'}
        assert reader.duration == 2_990_000_000 + 1
        digests = {c.topic: c.digest for c in reader.connections}
        assert digests['/clock'] == JAZZY.hash_rihs01('rosgraph_msgs/msg/Clock')
        for conn, t, raw in reader.messages([c for c in reader.connections
                                             if c.topic == '/rov/imu/data']):
            msg = JAZZY.deserialize_cdr(raw, conn.msgtype)
            assert msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec == t
    info = yaml.safe_load((path / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
    assert info['ros_distro'] == 'jazzy' and info['relative_file_paths'] == ['bag_0.mcap']
    topic = next(t for t in info['topics_with_message_count']
                 if t['topic_metadata']['name'] == '/rov/imu/data')
    assert topic['topic_metadata']['offered_qos_profiles'][0]['reliability'] == 'best_effort'


def test_same_input_gives_identical_files(tmp_path):
    write_run(str(tmp_path / 'a' / 'bag'), seconds=1.0)
    write_run(str(tmp_path / 'b' / 'bag'), seconds=1.0)
    assert (tmp_path / 'a' / 'bag' / 'bag_0.mcap').read_bytes() == \
        (tmp_path / 'b' / 'bag' / 'bag_0.mcap').read_bytes()
    assert (tmp_path / 'a' / 'bag' / 'metadata.yaml').read_text() == \
        (tmp_path / 'b' / 'bag' / 'metadata.yaml').read_text()


def test_split_by_duration_and_size(tmp_path):
    written = write_run(str(tmp_path / 'd'), seconds=5.0, split_duration=2.0)
    info = yaml.safe_load((tmp_path / 'd' / 'metadata.yaml').read_text())
    files = info['rosbag2_bagfile_information']['relative_file_paths']
    assert files == [f'd_{i}.mcap' for i in range(len(files))] and len(files) >= 2
    with Reader(tmp_path / 'd') as reader:
        assert reader.message_count == len(written)
        assert sum(1 for _ in reader.messages()) == len(written)
    write_run(str(tmp_path / 's'), seconds=5.0, split_size=20_000, chunk_size=8_000)
    files = sorted(os.listdir(tmp_path / 's'))
    assert len([f for f in files if f.endswith('.mcap')]) >= 2
    series = read_series(str(tmp_path / 's'))
    assert len(series['/clock']['t']) == 500


def test_truncated_file_is_read_up_to_the_damage(tmp_path):
    write_run(str(tmp_path / 'bag'), seconds=4.0)
    data = (tmp_path / 'bag' / 'bag_0.mcap').read_bytes()
    cut = tmp_path / 'cut.mcap'
    cut.write_bytes(data[:len(data) * 2 // 3])
    bag = Bag(str(cut))
    assert len(bag.problems) == 1 and str(cut) in bag.problems[0]
    t = read_series(bag)['/clock']['t']
    assert len(t) > 100
    np.testing.assert_allclose(t, np.arange(len(t)) * 0.01, atol=1e-12)   # a gap-free prefix
    cut.write_bytes(data[:40])
    with pytest.raises(BagReadError, match='cut.mcap'):
        Bag(str(cut))


def test_unwritable_directory_and_full_disk_are_one_line_errors(tmp_path):
    blocker = tmp_path / 'file'
    blocker.write_text('x')
    with pytest.raises(BagError) as err:
        BagWriter(str(blocker / 'bag'))
    assert 'file/bag' in str(err.value) and '\n' not in str(err.value)
    busy = tmp_path / 'busy'
    busy.mkdir()
    (busy / 'other').write_text('x')
    with pytest.raises(BagError, match='not empty'):
        BagWriter(str(busy))
    # full disk: the second file of a split bag is /dev/full (every write fails, ENOSPC)
    w = BagWriter(str(tmp_path / 'full'), split_duration=1.0)
    os.symlink('/dev/full', tmp_path / 'full' / 'full_1.mcap')
    w.add_topic('/clock', 'rosgraph_msgs/msg/Clock')
    with pytest.raises(BagError, match='No space left on device') as err:
        for k in range(300):
            w.write('/clock', k * 10_000_000, clock(k * 10_000_000))
    assert 'full_1.mcap' in str(err.value) and '\n' not in str(err.value)


@pytest.mark.parametrize('compression', ['zstd', 'lz4', ''])
def test_mcap_file_equals_what_the_mcap_writer_writes(tmp_path, compression):
    """bag/mcap_file.py packs the records itself: the file must be byte for byte the one mcap's
    Writer writes for the same calls (a channel registered between chunks, one after the last
    chunk, chunks of several channels with unsorted arrivals, the metadata record)."""
    from mcap.writer import CompressionType, Writer
    from vessel_sim.bag.mcap_file import McapFile
    kind = {'zstd': CompressionType.ZSTD, 'lz4': CompressionType.LZ4, '': CompressionType.NONE}
    rng = np.random.default_rng(3)
    chunks = [[(int(t), i, int(ch), rng.bytes(int(n))) for i, (t, ch, n) in enumerate(zip(
        rng.integers(0, 10**9, 40) + 10**9 * c, rng.integers(1, 3 + c, 40),
        rng.integers(4, 200, 40)))] for c in range(3)]
    ours, theirs = open(tmp_path / 'ours.mcap', 'wb'), open(tmp_path / 'theirs.mcap', 'wb')
    a = McapFile(ours, compression, 'ros2', 'test')
    b = Writer(theirs, chunk_size=2 ** 62, compression=kind[compression])
    b.start(profile='ros2', library='test')
    for w in (a, b):
        w.register_schema('std_msgs/msg/String', 'ros2msg', b'string data')
    for c, chunk in enumerate(chunks + [[]]):
        for w in (a, b):
            w.register_channel(f'/topic{c}', 'cdr', 1, {'k': str(c)})
        chunk.sort()
        a.write_chunk(chunk)
        for t, _, ch, data in chunk:
            b.add_message(channel_id=ch, log_time=t, data=data, publish_time=t, sequence=0)
        b.flush()
    for w in (a, b):
        w.add_metadata('rosbag2', {'serialized_metadata': 'x: 1'})
    a.finish()
    b.finish()
    ours.close()
    theirs.close()
    assert (tmp_path / 'ours.mcap').read_bytes() == (tmp_path / 'theirs.mcap').read_bytes()
