"""rosbag2 bag metadata (version 9): `metadata.yaml` beside the files and the `rosbag2` MCAP
metadata record. Field order follows rosbag2_storage's YAML encoder."""
import os

import yaml

from .qos import to_v9

VERSION = 9
ROS_DISTRO = 'jazzy'


class FileStats:
    """Message count and time span of one bag file (or the whole bag)."""

    def __init__(self, path=''):
        self.path = path
        self.count = 0
        self.start = None
        self.end = None

    def add(self, t_ns):
        self.count += 1
        self.start = t_ns if self.start is None else min(self.start, t_ns)
        self.end = t_ns if self.end is None else max(self.end, t_ns)

    def merge(self, other):
        if other.count:
            self.count += other.count
            self.start = other.start if self.start is None else min(self.start, other.start)
            self.end = other.end if self.end is None else max(self.end, other.end)

    def start_ns(self):
        return self.start or 0

    def duration_ns(self):
        return 0 if self.start is None else self.end - self.start


def bag_metadata(topics, counts, files, compression=''):
    """topics: list of dicts name, type, qos (list of profile dicts), hash; counts: name -> n;
    files: list of FileStats in order."""
    total = FileStats()
    for f in files:
        total.merge(f)
    return {
        'version': VERSION,
        'storage_identifier': 'mcap',
        'duration': {'nanoseconds': total.duration_ns()},
        'starting_time': {'nanoseconds_since_epoch': total.start_ns()},
        'message_count': total.count,
        'topics_with_message_count': [
            {'topic_metadata': {'name': t['name'], 'type': t['type'],
                                'serialization_format': 'cdr',
                                'offered_qos_profiles': [to_v9(q) for q in t['qos']],
                                'type_description_hash': t['hash']},
             'message_count': counts.get(t['name'], 0)}
            for t in topics],
        # chunk compression inside MCAP is storage-level: rosbag2 leaves these empty
        'compression_format': '',
        'compression_mode': '',
        'relative_file_paths': [os.path.basename(f.path) for f in files],
        'files': [{'path': os.path.basename(f.path),
                   'starting_time': {'nanoseconds_since_epoch': f.start_ns()},
                   'duration': {'nanoseconds': f.duration_ns()},
                   'message_count': f.count} for f in files],
        'custom_data': None,
        'ros_distro': ROS_DISTRO,
    }


def dump(meta):
    return yaml.safe_dump(meta, default_flow_style=False, sort_keys=False)


def write_metadata_yaml(bag_dir, meta):
    """Write `metadata.yaml` atomically (a reader never sees half a file)."""
    path = os.path.join(bag_dir, 'metadata.yaml')
    tmp = path + '.tmp'
    with open(tmp, 'w', encoding='utf-8') as f:
        f.write(dump({'rosbag2_bagfile_information': meta}))
    os.replace(tmp, path)
    return path
