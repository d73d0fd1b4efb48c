"""Topic-level test support: nodes as separate processes, a probe node in the test process.

Each `RosGraph` gets its own ROS_DOMAIN_ID (discovery is localhost-only, see conftest.py), so
tests never see each other's traffic, even when a process outlives its test.
"""
import os
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, 'ros_ws', 'src', 'vessel_sim'))
from vessel_sim.tools.ros2run import executable_path  # noqa: E402
from vessel_sim.domains import DomainBlock  # noqa: E402
from vessel_sim.tools.run import stop_process  # noqa: E402

# 20 domains of 20..99 for this test run, held while it lasts: test runs of two clones on one
# host never share one (a graph run in another's domain mixes both recordings)
_BLOCK = DomainBlock(20, 100, 20)


PROBE = '/test_probe'


def next_domain_id():
    return _BLOCK.next()


class RosGraph:
    def __init__(self, tmp_path):
        self.domain_id = next_domain_id()
        self.tmp = tmp_path
        self.env = dict(os.environ, ROS_DOMAIN_ID=str(self.domain_id),
                        ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST')
        self.procs = []
        self.context = None
        self.node = None
        self.participant = None
        self.subscriptions = []
        self.latched_pubs = []

    # -- processes -----------------------------------------------------------------------------
    def start(self, package, executable, *args, **ros_args):
        """Start an installed executable as `ros2 run` would."""
        return self._launch([executable_path(package, executable)], executable, args, **ros_args)

    def start_script(self, path, *args, **ros_args):
        """Start a Python script of the tests (a test-only node) with this Python."""
        return self._launch([sys.executable, path], os.path.basename(path)[:-3], args,
                            **ros_args)

    def _launch(self, exe, executable, args, ns=None, params=None, name=None, remaps=()):
        ros = ['--ros-args']
        if ns:
            ros += ['-r', f'__ns:={ns}']
        for remap in remaps:
            ros += ['-r', remap]
        for k, v in (params or {}).items():
            ros += ['-p', f'{k}:={_text(v)}']
        cmd = exe + list(args) + (ros if len(ros) > 1 else [])
        log = open(self.tmp / f'{name or executable}-{len(self.procs)}.log', 'w+')
        proc = subprocess.Popen(cmd, env=self.env, stdout=log, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL)
        self.procs.append((proc, log))
        return proc

    def output(self, proc):
        for p, log in self.procs:
            if p is proc:
                log.flush()
                log.seek(0)
                return log.read()
        return ''

    def stop(self, proc, sig=signal.SIGINT, timeout=10.0):
        return stop_process(proc, sig, timeout)

    def close(self):
        for proc, log in self.procs:
            self.stop(proc)
            log.close()
        if self.node is not None:
            self.node.destroy_node()
            self.context.try_shutdown()

    # -- the probe node in this process --------------------------------------------------------
    def probe(self):
        if self.node is None:
            import rclpy
            from vessel_sim.nodes.common import ros_init
            self.context = rclpy.Context()
            ros_init(context=self.context, domain_id=self.domain_id)
            self.node = rclpy.create_node('test_probe', context=self.context)
            from rclpy.executors import SingleThreadedExecutor
            self.executor = SingleThreadedExecutor(context=self.context)
            self.executor.add_node(self.node)
        return self.node

    def collect(self, msg_type, topic, qos=1000):
        """Subscribe; returns a list that fills with (wall time, message)."""
        box = []
        sub = self.probe().create_subscription(msg_type, topic,
                                               lambda m: box.append((time.monotonic(), m)), qos)
        self.subscriptions.append((sub.topic_name, sub))
        if self.participant is not None:
            self.participant.read(sub.topic_name, sub)
        return box

    def matched(self, *topics):
        """True once each of the probe's subscriptions to these topics is matched to a publisher:
        its side of the match; a publisher waits for its own side (e.g. the player's
        --wait-for), and a sample it sends once both sides are matched is not lost."""
        subs = [sub for topic, sub in self.subscriptions if topic in topics]
        return len(subs) >= len(topics) and all(sub.get_publisher_count() > 0 for sub in subs)

    def lockstep(self, *namespaces):
        """Make the probe a lockstep participant that never ticks (as the recorder is) in these
        namespaces: a plant told to expect PROBE starts only once everything the probe
        subscribes to and publishes with `latched` is matched (docs/lockstep.md)."""
        from vessel_sim.nodes.static_participant import StaticParticipant
        self.participant = StaticParticipant(self.probe())
        for topic, sub in self.subscriptions:
            self.participant.read(topic, sub)
        for pub in self.latched_pubs:
            self.participant.published(pub.topic_name, pub)
        for ns in namespaces:
            self.participant.join(ns)

    def latched(self, msg_type, topic, msg):
        """Publish `msg` on a transient-local topic (setpoints); returns the publisher. Call it
        before `lockstep`: a participant's setpoints are all announced in its first
        announcement (a controller admitted before they are announced would not wait for them)."""
        from vessel_sim.nodes.common import LATCHED
        assert self.participant is None, 'latched() before lockstep()'
        pub = self.probe().create_publisher(msg_type, topic, LATCHED)
        pub.publish(msg)
        self.latched_pubs.append(pub)
        return pub

    def spin_until(self, predicate, timeout):
        """Spin the probe until predicate() is true or timeout [s]; returns predicate()."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if predicate():
                return True
            if self.participant is not None:
                self.participant.evaluate()
            self.executor.spin_once(timeout_sec=0.05)
        return bool(predicate())


def _text(v):
    if isinstance(v, bool):
        return 'true' if v else 'false'
    if isinstance(v, (list, tuple)):
        return '[' + ', '.join(f"'{x}'" if isinstance(x, str) else _text(x) for x in v) + ']'
    return str(v)
