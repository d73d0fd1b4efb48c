"""Bags of scenarios made with the library loop (the graph writes the same bytes, see
test_tf_tree.py) and their messages decoded, for tests that look into what a bag holds."""
from rclpy.serialization import deserialize_message

from vessel_sim import registry
from vessel_sim.bag.reader import Bag
from vessel_sim.runtime import library
from vessel_sim.runtime.cdr import message_class
from vessel_sim.scenario import load_scenario

# each vessel's reference scenario (its manifest's)
REFERENCE = {name: m.reference.scenario for name, m in registry.vessels().items()}


def library_bag(out_dir, scenario, duration):
    """Run `scenario` for `duration` s with the library loop into out_dir; returns the Bag."""
    return Bag(library.run(load_scenario(scenario, [f'duration={duration}']), str(out_dir)))


def decoded(bag):
    """{topic: [(log time ns, message)]}."""
    classes = {name: message_class(t.type) for name, t in bag.topics.items()}
    out = {name: [] for name in bag.topics}
    for t, topic, data in bag.messages():
        out[topic].append((t, deserialize_message(data, classes[topic])))
    return out
