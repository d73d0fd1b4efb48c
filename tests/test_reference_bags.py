"""The bag of each vessel's reference scenario decodes fully with an independent ROS 2 bag
reader (rosbags, which shares no code with the project's writer): every message of every topic,
with the types it learns from the bag's own schemas, vessel_msgs included. The library loop
writes the same bytes as the graph (test_determinism.py), so its bags stand for both."""
from pathlib import Path

import pytest
from rosbags.highlevel import AnyReader
from rosbags.typesys import Stores, get_typestore

from library_runs import REFERENCE, library_bag
from vessel_sim.bag.reader import Bag


@pytest.mark.parametrize('vessel', sorted(REFERENCE))
def test_every_message_decodes_with_rosbags(vessel, tmp_path):
    bag = library_bag(tmp_path, REFERENCE[vessel], 3.0)
    ours = {}
    for _, topic, _ in Bag(bag.path).messages():
        ours[topic] = ours.get(topic, 0) + 1
    decoded = {}
    with AnyReader([Path(bag.path)], default_typestore=get_typestore(Stores.EMPTY)) as reader:
        types = {c.topic: c.msgtype for c in reader.connections}
        for connection, _, raw in reader.messages():
            msg = reader.deserialize(raw, connection.msgtype)
            assert msg.__msgtype__ == connection.msgtype
            decoded[connection.topic] = decoded.get(connection.topic, 0) + 1
    assert decoded == ours
    assert types[f'/{vessel}/state'] == 'vessel_msgs/msg/VesselState'
    assert types['/tf'] == 'tf2_msgs/msg/TFMessage' and decoded[f'/{vessel}/odom'] > 10
