"""ROS plumbing shared by every node of the emulator (plant, participants, tools).

- `NodeParams`: the node's ROS parameters read through the project's one validator
  (vessel_sim/parameters.py); a bad value ends the process with one line naming it.
- `make_executor`: rclpy's EventsExecutor where rclpy has it (>= 7.1.4), else the standard one.
- `run_nodes`: spin nodes, turning ParameterError and Ctrl-C into a clean one-line exit.
- QoS profiles of the graph.
"""
import array
import gc
import os
import signal
import sys
import threading
import weakref

import rclpy
import yaml
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from ..dds import use_project_profile
from ..parameters import ParameterError, ParamReader

# Sensors, states and commands: reliable with a deep history, so that a lockstep plant that
# outruns a loaded recorder for a moment loses no sample.
RELIABLE = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                      history=HistoryPolicy.KEEP_LAST, durability=DurabilityPolicy.VOLATILE)
CLOCK_QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                       history=HistoryPolicy.KEEP_LAST)
# Setpoints and static descriptions: late joiners get what was published before they matched.
LATCHED = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                     history=HistoryPolicy.KEEP_LAST, durability=DurabilityPolicy.TRANSIENT_LOCAL)
# The lockstep barrier's announcements (docs/lockstep.md): a participant that matches late still
# gets the recent ones.
LOCKSTEP_QOS = LATCHED
LOCKSTEP_TOPIC = '_lockstep'
# [s] wall: in the compatibility mode only (outside controllers answering /clock, docs/lockstep.md)
# a start-up /clock that goes unanswered this long is sent again
NUDGE_AFTER = 1.0
ACCEPTED_EVERYWHERE = ('use_sim_time', 'start_type_description_service')   # rclpy's own


def make_executor(context=None):
    """The EventsExecutor (rclpy >= 7.1.4: about 4x the messages per second of the standard
    executor here; one thread, no guard conditions), else SingleThreadedExecutor."""
    try:
        from rclpy.experimental import EventsExecutor
    except ImportError:
        from rclpy.executors import SingleThreadedExecutor
        return SingleThreadedExecutor(context=context)
    return EventsExecutor(context=context)


def _plain(value):
    return list(value) if isinstance(value, (array.array, tuple)) else value


def wildcard_parameters(argv=None):
    """Names given only in the wildcard sections ('/**', '/**/plant'...) of the --params-file
    files of the command line: meant for every node, not addressed to one by name."""
    argv = sys.argv if argv is None else argv
    wild, named = set(), set()
    for i, arg in enumerate(argv[:-1]):
        if arg != '--params-file':
            continue
        try:
            with open(argv[i + 1]) as f:
                sections = yaml.safe_load(f) or {}
        except (OSError, yaml.YAMLError):
            continue                     # rcl itself reports an unreadable params file
        for key, body in sections.items():
            names = _flat_names((body or {}).get('ros__parameters') or {})
            (wild if '*' in str(key) else named).update(names)
    return wild - named


def _flat_names(tree, prefix=''):
    out = set()
    for k, v in tree.items():
        out |= _flat_names(v, f'{prefix}{k}.') if isinstance(v, dict) else {f'{prefix}{k}'}
    return out


class NodeParams(ParamReader):
    """A node's parameters (all overrides are declared at construction:
    `automatically_declare_parameters_from_overrides=True`) read with the project's validator.
    A parameter the node reads but nobody set is declared with its default, so `ros2 param`
    shows it; `finish()` names an override addressed to the node that it does not know (one
    from a wildcard section of a params file is for every node, and not an error)."""

    def __init__(self, node):
        given = {name: _plain(p.value) for name, p in node.get_parameters_by_prefix('').items()
                 if name not in ACCEPTED_EVERYWHERE and not name.startswith('qos_overrides.')}
        super().__init__(given)
        self.node = node

    def unknown(self):
        wild = wildcard_parameters()
        return [k for k in super().unknown() if k not in wild]

    def _lookup(self, key, default):
        given, value = super()._lookup(key, default)
        if not given and default is not None and not self.node.has_parameter(key):
            try:
                self.node.declare_parameter(key, _plain(default),
                                            ParameterDescriptor(dynamic_typing=True))
            except (TypeError, ValueError):    # a default ROS cannot hold: not shown
                pass
        return given, value


def ros_log(node):
    """log(level, text) for ROS-free code, onto the node's logger; levels as DiagnosticStatus
    (0 OK: info, 1 WARN, 2 ERROR). One call per level: rclpy ties a severity to a call site."""
    logger = node.get_logger()

    def log(level, text):
        if level >= 2:
            logger.error(text)
        elif level == 1:
            logger.warning(text)
        else:
            logger.info(text)
    return log


def spin_until_shutdown(*nodes, executor=None):
    """Spin until rclpy shuts down (SIGINT/SIGTERM). The EventsExecutor's own spin() is not woken
    by rclpy's signal handler, so it runs in short spin_once calls that return on every event."""
    executor = executor or make_executor()
    for node in nodes:
        executor.add_node(node)
    while rclpy.ok():
        executor.spin_once(timeout_sec=0.1)


def stopped_by_signal():
    """True once rclpy's SIGINT/SIGTERM handler has shut the context down. It does so from its
    own thread, so a publish or wait already under way fails ('context is invalid'): that is the
    stop the user asked for, not an error, and the node still exits 0."""
    return not rclpy.ok()


def ros_init(**kwargs):
    """rclpy.init(**kwargs) with the project's DDS profile unless the user chose one
    (vessel_sim/dds)."""
    use_project_profile()
    rclpy.init(**kwargs)


def _interrupted(signum, frame):
    """Python's part of a SIGINT: nothing (rclpy's part stops the node)."""


def run(factory, args=None, spin=None, errors=None, prog=None):
    """Create a node with `factory()`, spin it (or `spin(node)`), close and destroy it; returns
    the exit code. A ParameterError, or an error of a class in `errors` ({class: exit code}),
    ends it with one line on stderr, `prog: message` (ParameterError: exit code 2). SIGINT and
    SIGTERM end it cleanly (0), also when the signal lands while an error is handled."""
    prog = prog or os.path.basename(sys.argv[0])
    errors = {ParameterError: 2, **(errors or {})}
    kinds = tuple(errors)
    code = 0

    def report(err):
        nonlocal code
        print(f'{prog}: {err}', file=sys.stderr)
        code = next(c for cls, c in errors.items() if isinstance(err, cls))

    # SIGINT: rclpy's handler shuts the context down and the spin loops end; Python's own, which
    # rclpy's calls next, must not raise KeyboardInterrupt. Raised inside a callback that the
    # EventsExecutor runs from C++, it ends in std::terminate, and the recorder loses the chunk
    # it has not yet written. Set before rclpy.init, which keeps it as the handler to chain to.
    signal.signal(signal.SIGINT, _interrupted)
    ros_init(args=args)
    node = None
    try:
        try:
            node = factory()
            (spin or spin_until_shutdown)(node)
        except kinds as err:
            report(err)
        except Exception:
            if not stopped_by_signal():
                raise
    except rclpy.executors.ExternalShutdownException:
        pass
    finally:
        # no second interrupt during the cleanup (the recorder's bag)
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        if node is not None:
            close = getattr(node, 'close', None)
            try:
                if close is not None:
                    close()
            except kinds as err:
                report(err)
            node.destroy_node()
        if rclpy.ok():
            rclpy.try_shutdown()
    return code


def run_node(factory, args=None, spin=None, errors=None):
    """Console-script entry point: run(...) and exit with its code. Once the node is gone (with
    its last ROS node goes the process's DDS participant, which tells the others it has left)
    and no other thread works, the process ends at once: the interpreter's teardown and the exit
    handler of Fast DDS, whose DomainParticipantFactory destructor sleeps 100 ms, have nothing
    left to do and would only delay whoever waits for the node (scripts/run for the plant)."""
    made = []

    def make():
        node = factory()
        made.append(weakref.ref(node))
        return node
    code = run(make, args=args, spin=spin, errors=errors)
    gc.unfreeze()       # a node that froze its start-up objects (the plant) is among them
    gc.collect()        # its reference cycles, and the executor they hold with its ROS nodes
    sys.stdout.flush()
    sys.stderr.flush()
    if made and made[0]() is None and all(t.daemon for t in threading.enumerate()
                                          if t is not threading.main_thread()):
        os._exit(code)
    sys.exit(code)
