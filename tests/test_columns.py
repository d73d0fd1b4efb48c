"""The CDR -> columns decoder (vessel_sim/bag/columns.py) against two independent decoders:
rosbags' deserializer, flattened here as read_series did before the columns (same keys, key
order, NaN fill, bit-identical values), and rclpy's deserialize_message for the values of every
field of every message type the emulator records. Then what the columns promise of their own:
a field constant over a topic is held once, sequences whose length varies, messages of many
layouts, series read while messages keep coming, a truncated bag, bad input."""
import re

import numpy as np
import pytest
from rosbags.typesys import Stores, get_typestore, get_types_from_msg

from library_runs import REFERENCE, decoded, library_bag
from vessel_sim.bag import columns as columns_module
from vessel_sim.bag.cdr_layout import LayoutError, typestore
from vessel_sim.bag.columns import Columns
from vessel_sim.bag.reader import Bag
from vessel_sim.bag.series import read_series

SCENARIOS = {**REFERENCE, 'submarine_trim': 'submarine_s15_automatic_trim_dz008'}
JAZZY = get_typestore(Stores.ROS2_JAZZY)
STRING = re.compile(r'^(sequence<)?w?string')      # rclpy's kinds of text fields


# ---- the reference: rosbags' message objects, flattened as read_series did -------------------
def _flatten(msg, prefix, out):
    for name in msg.__dataclass_fields__:      # rosbags lists the type's constants here too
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
                    _flatten(item, f'{key}.{i}.', out)
                elif isinstance(item, (bool, int, float)):
                    out[f'{key}.{i}'] = float(item)
        elif hasattr(value, '__dataclass_fields__'):
            _flatten(value, key + '.', out)


def reference_series(messages, decode):
    """{topic: {'t': array, key: array}} of (log_ns, topic, data) decoded by `decode`."""
    rows = {}
    for log_ns, topic, data in messages:
        msg = decode(topic, data)
        flat = {}
        _flatten(msg, '', flat)
        stamp = getattr(getattr(msg, 'header', None), 'stamp', None)
        t = stamp.sec + stamp.nanosec * 1e-9 if hasattr(stamp, 'nanosec') else log_ns * 1e-9
        rows.setdefault(topic, []).append((t, flat))
    out = {}
    for topic, items in rows.items():
        items.sort(key=lambda item: item[0])
        keys = {}
        for _, flat in items:
            keys.update(dict.fromkeys(flat))
        out[topic] = {'t': np.array([t for t, _ in items]),
                      **{k: np.array([flat.get(k, np.nan) for _, flat in items]) for k in keys}}
    return out


def rosbags_decoder(topics):
    stores = {name: typestore(t.type, t.definition, t.encoding) for name, t in topics.items()}
    return lambda topic, data: stores[topic].deserialize_cdr(data, topics[topic].type)


def assert_identical(got, want):
    assert list(got) == list(want)
    for topic in want:
        assert list(got[topic]) == list(want[topic]), topic
        for key, expected in want[topic].items():
            value = got[topic][key]
            assert value.dtype == np.float64 and value.shape == expected.shape, (topic, key)
            assert value.tobytes() == expected.tobytes(), (topic, key, value, expected)


@pytest.fixture(scope='module', params=sorted(SCENARIOS))
def bag(request, tmp_path_factory):
    return library_bag(tmp_path_factory.mktemp(request.param), SCENARIOS[request.param], 2.0)


@pytest.mark.parametrize('batch_rows', [5, columns_module.BATCH_ROWS])
def test_series_equal_the_rosbags_reading_bit_for_bit(bag, batch_rows, monkeypatch):
    monkeypatch.setattr(columns_module, 'BATCH_ROWS', batch_rows)    # many flushes, and one
    want = reference_series(bag.messages(), rosbags_decoder(bag.topics))
    assert_identical(read_series(bag), want)
    some = sorted(want)[::3]
    assert_identical(read_series(bag, some), {k: want[k] for k in want if k in some})


# ---- rclpy's decoder, for the values of every field ------------------------------------------
def _rclpy_leaves(msg, prefix, out):
    for name, kind in msg.get_fields_and_field_types().items():
        value, key = getattr(msg, name), prefix + name
        if STRING.match(kind):
            continue
        if hasattr(value, 'get_fields_and_field_types'):
            _rclpy_leaves(value, key + '.', out)
        elif kind.startswith('sequence<') or kind.endswith(']'):
            for i, item in enumerate(value):
                if hasattr(item, 'get_fields_and_field_types'):
                    _rclpy_leaves(item, f'{key}.{i}.', out)
                else:
                    out[f'{key}.{i}'] = _number(item)
        else:
            out[key] = _number(value)


def _number(value):
    return float(value[0] if isinstance(value, bytes) else value)     # octet: bytes of one


def test_values_equal_rclpy_deserialize_message(bag):
    series = read_series(bag)
    for topic, items in decoded(bag).items():
        if not items:
            continue
        s = series[topic]
        times = [m.header.stamp.sec + m.header.stamp.nanosec * 1e-9 if hasattr(m, 'header')
                 else log_ns * 1e-9 for log_ns, m in items]
        order = sorted(range(len(items)), key=times.__getitem__)
        assert s['t'].tolist() == [times[i] for i in order], topic
        rows = []
        for i in order:
            leaves = {}
            _rclpy_leaves(items[i][1], '', leaves)
            rows.append(leaves)
        keys = dict.fromkeys(k for leaves in rows for k in leaves)
        assert set(keys) <= set(s), (topic, set(keys) - set(s))
        for key in keys:
            want = np.array([leaves.get(key, np.nan) for leaves in rows])
            np.testing.assert_array_equal(s[key], want, err_msg=f'{topic} {key}')


# ---- what the columns hold -------------------------------------------------------------------
def test_a_field_constant_over_a_topic_is_held_once(bag, monkeypatch):
    monkeypatch.setattr(columns_module, 'BATCH_ROWS', 16)    # runs held across many batches
    columns = Columns()
    for name, t in bag.topics.items():
        columns.add_topic(name, t.type, t.definition, t.encoding)
    for log_ns, topic, data in bag.messages():
        columns.add(topic, log_ns, data)
    series = columns.series()
    constant = varying = 0
    for topic, s in series.items():
        n = len(s['t'])
        held = columns.held(topic)
        for key, count in held.items():
            values = s[key]
            bits = values.view(np.uint64)
            if (bits == bits[0]).all():
                assert count == 1, (topic, key, count)
                constant += 1
            else:
                assert 1 < count <= n, (topic, key, count)
                varying += 1
    assert constant > varying > 0          # covariances, frame-fixed fields, idle actuators...


def message_text(store, type_name):
    return store.generate_msgdef(type_name, ros_version=2)[0]


KINDS = """std_msgs/Header header
bool flag
byte b
char c
int8 i8
int16 i16
uint16 u16
int64 i64
uint64 u64
float32 f32
float64 t
string text
float32[3] f3
string[2] names
bool[] flags
int16[] shorts
float64[] doubles
string[] words
geometry_msgs/Point[2] points
diagnostic_msgs/KeyValue[] pairs
geometry_msgs/Vector3[] vectors
uint8 LEVEL=3
float64 GAIN=1.5
string NAME="x"
"""


@pytest.fixture(scope='module')
def kinds():
    """A type with every kind of field, and messages whose sequences and strings vary,
    serialized by rosbags (not by the project's encoder)."""
    store = get_typestore(Stores.ROS2_JAZZY)
    store.register(get_types_from_msg(KINDS, 'test_msgs/msg/Kinds'))
    T = store.types
    rng = np.random.default_rng(5)
    messages = []
    for k in range(60):
        n = int(rng.integers(0, 4))
        msg = T['test_msgs/msg/Kinds'](
            header=T['std_msgs/msg/Header'](
                stamp=T['builtin_interfaces/msg/Time'](  # out of order, with ties
                    sec=int(rng.integers(0, 5)), nanosec=int(rng.integers(0, 3)) * 10**8),
                frame_id='f' * int(rng.integers(0, 9))),
            flag=bool(k % 2), b=int(rng.integers(-128, 128)), c=int(rng.integers(0, 256)),
            i8=-3, i16=int(rng.integers(-30000, 30000)), u16=65535, i64=-(2**62) - k,
            u64=2**64 - 1 - k, f32=float(np.float32(rng.normal())), t=-1.0 * k, text='t' * (k % 7),
            f3=rng.normal(size=3).astype(np.float32), names=['a' * (k % 3), 'bc'],
            flags=rng.integers(0, 2, size=n).astype(bool),
            shorts=rng.integers(-5, 5, size=(k % 5)).astype(np.int16),
            doubles=np.full(n, np.nan) if k == 7 else rng.normal(size=n),
            words=['w' * (i + k % 4) for i in range(n)],
            points=[T['geometry_msgs/msg/Point'](x=float(k), y=0.5, z=-1.0)] * 2,
            pairs=[T['diagnostic_msgs/msg/KeyValue'](key='k' * i, value='v') for i in range(n)],
            vectors=[T['geometry_msgs/msg/Vector3'](x=rng.normal(), y=float(i), z=1.0)
                     for i in range((k * 7) % 4)])
        messages.append((k * 1000, bytes(store.serialize_cdr(msg, 'test_msgs/msg/Kinds'))))
    return store, message_text(store, 'test_msgs/msg/Kinds'), messages


@pytest.mark.parametrize('batch_rows', [1, 4, 7, columns_module.BATCH_ROWS])
def test_every_kind_of_field_varying_lengths_and_out_of_order_stamps(kinds, batch_rows,
                                                                      monkeypatch):
    monkeypatch.setattr(columns_module, 'BATCH_ROWS', batch_rows)
    store, text, messages = kinds
    columns = Columns()
    columns.add_topic('/kinds', 'test_msgs/msg/Kinds', text)
    for log_ns, data in messages:
        columns.add('/kinds', log_ns, data)
    want = reference_series(((t, '/kinds', d) for t, d in messages),
                            lambda _, d: store.deserialize_cdr(d, 'test_msgs/msg/Kinds'))
    got = columns.series()
    assert_identical(got, want)
    s = got['/kinds']
    assert np.isnan(s['doubles.2']).any() and not np.isnan(s['doubles.2']).all()
    assert 'LEVEL' in s and 'NAME' not in s and 'text' not in s
    assert (s['t'] <= 0).all()        # a field named t stands for the time, as it always has
    assert columns.held('/kinds')['u16'] == 1 and columns.held('/kinds')['GAIN'] == 1


def test_more_layouts_than_kept_and_a_growing_count(monkeypatch):
    """DiagnosticArray with a message text of every length (a layout each, more than the cache
    keeps) and a status list that grows: /diagnostics as a long run writes it."""
    monkeypatch.setattr(columns_module, 'MAX_LAYOUTS', 8)
    T = JAZZY.types
    messages = []
    for k in range(300):
        statuses = [T['diagnostic_msgs/msg/DiagnosticStatus'](
            level=i % 3, name=f'plant {i}', message='x' * (k % 40), hardware_id='',
            values=[T['diagnostic_msgs/msg/KeyValue'](key='count', value=str(k))])
            for i in range(1 + k // 100)]
        msg = T['diagnostic_msgs/msg/DiagnosticArray'](
            header=T['std_msgs/msg/Header'](
                stamp=T['builtin_interfaces/msg/Time'](sec=k // 10, nanosec=0), frame_id=''),
            status=statuses)
        messages.append((k, bytes(JAZZY.serialize_cdr(msg, 'diagnostic_msgs/msg/DiagnosticArray'))))
    columns = Columns()
    columns.add_topic('/diagnostics', 'diagnostic_msgs/msg/DiagnosticArray',
                      message_text(JAZZY, 'diagnostic_msgs/msg/DiagnosticArray'))
    for log_ns, data in messages:
        columns.add('/diagnostics', log_ns, data)
    want = reference_series(((t, '/diagnostics', d) for t, d in messages),
                            lambda _, d: JAZZY.deserialize_cdr(d, 'diagnostic_msgs/msg/'
                                                               'DiagnosticArray'))
    assert_identical(columns.series(), want)
    level = columns.series()['/diagnostics']['status.2.level']
    assert np.isnan(level[:200]).all() and (level[200:] == 2.0).all()


def test_series_read_while_messages_keep_coming(bag):
    messages = list(bag.messages())
    half = len(messages) // 2
    columns = Columns()
    for name, t in bag.topics.items():
        columns.add_topic(name, t.type, t.definition, t.encoding)
    for log_ns, topic, data in messages[:half]:
        columns.add(topic, log_ns, data)
    early = columns.series()
    decode = rosbags_decoder(bag.topics)
    for log_ns, topic, data in messages[half:]:
        columns.add(topic, log_ns, data)
    assert_identical(early, reference_series(messages[:half], decode))
    assert_identical(columns.series(), reference_series(messages, decode))


def test_a_truncated_bag_reads_as_far_as_it_goes(tmp_path):
    bag = library_bag(tmp_path / 'run', REFERENCE['rov'], 12.0)    # chunks of 768 KiB: three
    path = next((tmp_path / 'run' / 'bag').glob('*.mcap'))
    data = path.read_bytes()
    cut = tmp_path / 'cut.mcap'
    cut.write_bytes(data[:len(data) * 3 // 4])
    damaged = Bag(str(cut))
    assert damaged.problems
    got = read_series(damaged)
    assert 0 < len(got['/clock']['t']) < bag.topics['/clock'].count
    assert_identical(got, reference_series(damaged.messages(), rosbags_decoder(damaged.topics)))


def test_bad_input_is_one_line_naming_the_topic():
    columns = Columns()
    text = message_text(JAZZY, 'sensor_msgs/msg/Range')
    columns.add_topic('/r', 'sensor_msgs/msg/Range', text)
    with pytest.raises(KeyError, match='/nope: not declared'):
        columns.add('/nope', 0, b'')
    with pytest.raises(LayoutError, match='/r: .*4 bytes'):
        columns.add('/r', 0, b'\x00\x01\x00\x00')
    assert columns.series() == {}         # what failed left nothing
    columns.add_topic('/w', 'test_msgs/msg/Wide', 'wstring w\nint32 x')   # laid out when used
    assert columns.series() == {}
    with pytest.raises(LayoutError, match='/w: w: type test_msgs/msg/wstring is not in the'):
        columns.add('/w', 0, b'\x00\x01\x00\x00' + bytes(12))
    good = bytes(JAZZY.serialize_cdr(JAZZY.types['sensor_msgs/msg/Range'](
        header=JAZZY.types['std_msgs/msg/Header'](
            stamp=JAZZY.types['builtin_interfaces/msg/Time'](sec=1, nanosec=2), frame_id='s'),
        radiation_type=0, field_of_view=0.1, min_range=0.0, max_range=1.0, range=0.5,
        variance=0.0), 'sensor_msgs/msg/Range'))
    with pytest.raises(LayoutError, match='/r: .*shorter'):
        columns.add('/r', 0, good[:-8])
    with pytest.raises(LayoutError, match='not CDR little endian'):
        columns.add('/r', 0, b'\x00\x00' + good[2:])      # big endian
    with pytest.raises(ValueError, match='/r: added as sensor_msgs/msg/Range'):
        columns.add_topic('/r', 'std_msgs/msg/String', '')
    columns.add('/r', 0, good)
    with pytest.raises(LayoutError, match='not CDR little endian'):
        columns.add('/r', 0, b'\x00\x00' + good[2:])      # the same layout, big endian
    s = columns.series()['/r']
    assert s['range'].tolist() == [0.5] and s['field_of_view'][0] == float(np.float32(0.1))
