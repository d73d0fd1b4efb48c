"""Open any rosbag2 MCAP bag (a bag directory, or a bare .mcap) without ROS, for the player,
`read_series` and the tools.

Complete files are read with the `rosbags` library (independent of the `mcap` writer the
recorder uses). A file `rosbags` refuses (no footer after `kill -9`, truncated copy, damaged
summary) is walked record by record by `salvage.scan`: what can be read is returned, and what is
wrong is listed in `Bag.problems`, each entry naming the file.
"""
import glob
import heapq
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import yaml
from rosbags.rosbag2.storage_mcap import McapReader

from . import salvage
from .qos import ENUM_NAMES


class BagReadError(RuntimeError):
    """Nothing readable: the message names the path and what is wrong."""


@dataclass
class Topic:
    name: str
    type: str                 # pkg/msg/Type
    definition: str           # ros2msg text with dependencies ('' if the bag has none)
    encoding: str             # schema encoding: ros2msg, ros2idl or ''
    serialization: str        # cdr
    qos: list = field(default_factory=list)   # profile dicts (see qos.py)
    type_hash: str = ''
    count: int = 0


def _qos_from_rosbags(q):
    def t(x):
        return (int(x.sec), int(x.nsec))
    return {'history': q.history.name.lower(), 'depth': int(q.depth),
            'reliability': q.reliability.name.lower(), 'durability': q.durability.name.lower(),
            'deadline': t(q.deadline), 'lifespan': t(q.lifespan),
            'liveliness': q.liveliness.name.lower(),
            'liveliness_lease_duration': t(q.liveliness_lease_duration),
            'avoid_ros_namespace_conventions': bool(q.avoid_ros_namespace_conventions)}


def _qos_from_yaml(text):
    """offered_qos_profiles metadata (v9 strings or v8 integers) -> profile dicts."""
    if not text:
        return []
    try:
        items = yaml.safe_load(text) or []
    except yaml.YAMLError:
        return []
    out = []
    for item in items:
        profile = {}
        for key, value in item.items():
            if key in ENUM_NAMES and isinstance(value, int):
                value = ENUM_NAMES[key].get(value, 'unknown')
            if isinstance(value, dict):
                value = (int(value.get('sec', 0)), int(value.get('nsec', 0)))
            profile[key] = value
        out.append(profile)
    return out


def channel_metadata(raw):
    """MCAP channel metadata (map<string, string> serialization) -> dict."""
    out, pos = {}, 0
    while pos + 4 <= len(raw):
        pair = []
        for _ in range(2):
            n = int.from_bytes(raw[pos:pos + 4], 'little')
            pair.append(bytes(raw[pos + 4:pos + 4 + n]).decode('utf-8', 'replace'))
            pos += 4 + n
        out[pair[0]] = pair[1]
    return out


def bag_files(path):
    """The .mcap files of a bag path: the file itself, metadata.yaml's list, or every *.mcap."""
    path = os.fspath(path)
    if os.path.isfile(path):
        return [path], []
    if not os.path.isdir(path):
        raise BagReadError(f'{path}: no such bag file or directory')
    problems = []
    meta_path = os.path.join(path, 'metadata.yaml')
    files = []
    if os.path.isfile(meta_path):
        try:
            with open(meta_path, encoding='utf-8') as f:
                info = yaml.safe_load(f)['rosbag2_bagfile_information']
            names = info.get('relative_file_paths') or []
            files = [os.path.join(path, n) for n in names]
            missing = [f for f in files if not os.path.isfile(f)]
            for f in missing:
                problems.append(f'{f}: listed in metadata.yaml but missing')
            files = [f for f in files if f not in missing]
        except (OSError, yaml.YAMLError, KeyError, TypeError) as err:
            problems.append(f'{meta_path}: unreadable ({err}); using the .mcap files found')
            files = []
    if not files:
        def index(name):
            m = re.search(r'_(\d+)\.mcap$', name)
            return (int(m.group(1)) if m else -1, name)
        files = sorted(glob.glob(os.path.join(path, '*.mcap')), key=index)
    if not files:
        raise BagReadError(f'{path}: no .mcap file in the bag directory')
    return files, problems


class Bag:
    """Topics and time-ordered raw messages of a bag (all its files)."""

    def __init__(self, path):
        self.path = os.fspath(path)
        files, self.problems = bag_files(self.path)
        self.topics = {}
        self.start_ns, self.end_ns = None, None     # log time span of the readable messages
        self._sources = []          # per file: iterator factory of (t, topic, data)
        for f in files:
            self._open_file(f)
        if not self.topics and self.problems:
            raise BagReadError('; '.join(self.problems))

    def _span(self, start, end):
        self.start_ns = start if self.start_ns is None else min(self.start_ns, start)
        self.end_ns = end if self.end_ns is None else max(self.end_ns, end)

    def _add_topic(self, topic):
        known = self.topics.get(topic.name)
        if known is None:
            self.topics[topic.name] = topic
        else:
            known.count += topic.count

    def _open_file(self, path):
        try:
            reader = McapReader(Path(path))     # rosbags' per-file MCAP storage reader
            reader.open()
        except Exception as err:    # noqa: BLE001 - any failure of the indexed read -> salvage
            self._salvage(path, str(err) or type(err).__name__)
            return
        for c in reader.connections:
            self._add_topic(Topic(
                name=c.topic, type=c.msgtype, definition=c.msgdef.data or '',
                encoding={'MSG': 'ros2msg', 'IDL': 'ros2idl'}.get(c.msgdef.format.name, ''),
                serialization=c.ext.serialization_format,
                qos=[_qos_from_rosbags(q) for q in c.ext.offered_qos_profiles],
                type_hash=channel_metadata(reader.channels[c.id].metadata)
                .get('topic_type_hash', ''), count=c.msgcount))
        if reader.metadata.message_count:
            self._span(reader.metadata.start_time, reader.metadata.end_time - 1)

        def source(topics, reader=reader):
            conns = [c for c in reader.connections if topics is None or c.topic in topics]
            try:
                for c, t, data in reader.messages(conns):
                    yield t, c.topic, data
            except Exception as err:    # noqa: BLE001 - a damaged chunk ends this file's stream
                self.problems.append(f'{path}: damaged data ({err}); stopped reading there')
        self._sources.append(source)

    def _salvage(self, path, reason):
        schemas, channels, messages, problems = salvage.scan(path)
        topic_of = {}
        for cid, (topic, sid, encoding, meta) in channels.items():
            name, schema_encoding, text = schemas.get(sid, ('', '', ''))
            topic_of[cid] = topic
            self._add_topic(Topic(name=topic, type=name, definition=text,
                                  encoding=schema_encoding, serialization=encoding,
                                  qos=_qos_from_yaml(meta.get('offered_qos_profiles', '')),
                                  type_hash=meta.get('topic_type_hash', ''),
                                  count=sum(1 for m in messages if m[0] == cid)))
        kept = sorted(((t, topic_of[cid], data) for cid, t, data in messages if cid in topic_of),
                      key=lambda m: m[0])
        if kept:
            self._span(kept[0][0], kept[-1][0])
        detail = '; '.join(problems) if problems else 'no summary'
        self.problems.append(f'{path}: not a complete MCAP file ({reason}); read the '
                             f'{len(kept)} messages before the damage [{detail}]')

        def source(topics, kept=kept):
            return (m for m in kept if topics is None or m[1] in topics)
        self._sources.append(source)

    def messages(self, topics=None):
        """(log time ns, topic, serialized data) in log-time order over all files."""
        wanted = None if topics is None else set(topics)
        return heapq.merge(*(s(wanted) for s in self._sources), key=lambda m: m[0])
