"""Hosts several lockstep participants (Laws) in one process, as a ROS 2 component container
does: one executor, and one /clock subscription for all their clocks (ten controllers do not each
take every /clock). Each participant is the same node it is under `ros2 run`.

    ros2 run vessel_sim container --ros-args --params-file params.yaml

The params file's `/container` section lists them, `package/executable@namespace[:name]`, and
each participant's parameters are in its own section (`/rov1/station_keeping: ...`):

    /container:
      ros__parameters: {participants: [vessel_control/station_keeping@/rov1, ...]}
"""
from rclpy.node import Node
from rclpy.time_source import TimeSource

from ..parameters import ParameterError
from ..registry import law_class
from .common import NodeParams, run_node, spin_until_shutdown
from .participant import Participant


def parse_entry(text):
    """'pkg/exe@/ns:name' -> (pkg, exe, ns, name or None)."""
    target, _, place = str(text).partition('@')
    package, _, executable = target.partition('/')
    ns, _, name = place.partition(':')
    if not package or not executable or not ns.startswith('/'):
        raise ParameterError('participants', text, "'package/executable@/namespace[:name]'")
    return package, executable, ns, name or None


class Container:
    def __init__(self):
        self.root = Node('container', automatically_declare_parameters_from_overrides=True)
        p = NodeParams(self.root)
        entries = [parse_entry(e) for e in p.raw('participants', []) or []]
        p.finish()
        self.time = TimeSource()            # sim time for every hosted node, from one /clock
        self.time.attach_node(self.root)
        self.time.ros_time_is_active = True
        self.nodes = []
        for package, executable, ns, name in entries:
            node = Participant(law_class(package, executable), name=name, namespace=ns,
                               use_sim_time=False)
            self.time.attach_clock(node.get_clock())
            self.nodes.append(node)

    def spin(self):
        spin_until_shutdown(self.root, *self.nodes)

    def destroy_node(self):
        for node in self.nodes:
            node.destroy_node()
        self.root.destroy_node()


def main(args=None):
    run_node(Container, args=args, spin=lambda c: c.spin())
