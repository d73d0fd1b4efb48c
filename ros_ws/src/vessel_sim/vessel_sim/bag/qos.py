"""QoS profiles as rosbag2 (metadata version 9) writes them: YAML with string enums.

A profile here is a plain dict (no rclpy): history, depth, reliability, durability, deadline,
lifespan, liveliness, liveliness_lease_duration (durations as (sec, nsec)),
avoid_ros_namespace_conventions. The recorder node converts rclpy profiles with `from_rclpy`.
"""
import yaml

# rmw "infinite" duration as rosbag2 writes it (RMW_DURATION_INFINITE split into sec/nsec)
INFINITE = (9223372036, 854775807)
DEFAULT = {'history': 'keep_last', 'depth': 10, 'reliability': 'reliable',
           'durability': 'volatile', 'deadline': INFINITE, 'lifespan': INFINITE,
           'liveliness': 'automatic', 'liveliness_lease_duration': INFINITE,
           'avoid_ros_namespace_conventions': False}
ENUM_NAMES = {
    'history': {0: 'system_default', 1: 'keep_last', 2: 'keep_all', 3: 'unknown'},
    'reliability': {0: 'system_default', 1: 'reliable', 2: 'best_effort', 3: 'unknown',
                    4: 'best_available'},
    'durability': {0: 'system_default', 1: 'transient_local', 2: 'volatile', 3: 'unknown',
                   4: 'best_available'},
    'liveliness': {0: 'system_default', 1: 'automatic', 3: 'manual_by_topic', 4: 'unknown',
                   5: 'best_available'},
}


def _duration(value):
    sec, nsec = value
    return {'sec': int(sec), 'nsec': int(nsec)}


def to_v9(profile):
    p = {**DEFAULT, **profile}
    return {
        'history': p['history'],
        'depth': int(p['depth']),
        'reliability': p['reliability'],
        'durability': p['durability'],
        'deadline': _duration(p['deadline']),
        'lifespan': _duration(p['lifespan']),
        'liveliness': p['liveliness'],
        'liveliness_lease_duration': _duration(p['liveliness_lease_duration']),
        'avoid_ros_namespace_conventions': bool(p['avoid_ros_namespace_conventions']),
    }


def profiles_yaml(profiles):
    """The `offered_qos_profiles` channel metadata string: a YAML list ('[]' when empty, which
    rosbag2's decoder reads as an empty list, where it would reject an empty string)."""
    if not profiles:
        return '[]'
    return yaml.safe_dump([to_v9(p) for p in profiles], default_flow_style=False,
                          sort_keys=False).strip()


def from_rclpy(qos):
    """rclpy QoSProfile -> plain profile dict."""
    def ns(duration):
        total = duration.nanoseconds
        return divmod(total, 1_000_000_000)
    return {
        'history': ENUM_NAMES['history'].get(int(qos.history), 'unknown'),
        'depth': int(qos.depth),
        'reliability': ENUM_NAMES['reliability'].get(int(qos.reliability), 'unknown'),
        'durability': ENUM_NAMES['durability'].get(int(qos.durability), 'unknown'),
        'deadline': ns(qos.deadline),
        'lifespan': ns(qos.lifespan),
        'liveliness': ENUM_NAMES['liveliness'].get(int(qos.liveliness), 'unknown'),
        'liveliness_lease_duration': ns(qos.liveliness_lease_duration),
        'avoid_ros_namespace_conventions': bool(qos.avoid_ros_namespace_conventions),
    }
