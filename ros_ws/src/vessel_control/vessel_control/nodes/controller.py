"""Base class of every controller node, and the lockstep protocol it follows.

Protocol (DESIGN.md section 5):
- The plant publishes the sensor samples of step k (stamped t_k), then `/clock` = t_k, and in
  lockstep mode waits for the commands it listed in `lockstep_topics` with a stamp >= t_k.
- A controller computes on `/clock` ticks that fall on its own period (`rate` parameter, sim time):
  it first takes every message already delivered (so it sees all samples of step k), hands them
  to their handlers in (stamp, subscription order) order — never in arrival order, which varies
  from run to run — then calls `step(t)`, which publishes commands stamped t. DDS does not
  order delivery across topics, so after the messages already there it keeps taking for a
  short grace period (`settle`, 2 ms of wall time) before it computes. Chained controllers
  (station keeping -> allocator) republish at once with the stamp of the command they react to.
- A repeated `/clock` for a tick already served republishes the last commands unchanged: the
  plant sends such a nudge only before its first completed lockstep round (endpoints still
  matching) or after a timeout, so a message lost at start-up cannot stall a lockstep run.

Setpoints (`setpoint/...`) take effect at their header stamp (sim time), not on arrival: a
scenario publishes its whole timeline at start-up on a transient-local topic, and a user who
publishes a setpoint stamped "now" sees it applied at the next tick. This keeps lockstep runs
deterministic whatever the delivery order. See `SetpointSchedule`.

Subclasses implement `step(t_ns)` and use `self.stamp(t_ns)` for headers.
"""
import time

import rclpy
from builtin_interfaces.msg import Time
from rclpy.executors import SingleThreadedExecutor
from rosgraph_msgs.msg import Clock

from vessel_sim.nodes.common import CLOCK_QOS, Diagnostics, declare_checked, run_node, \
    use_sim_time_override
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

SETPOINT_QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                          history=HistoryPolicy.KEEP_LAST,
                          durability=DurabilityPolicy.TRANSIENT_LOCAL)


def stamp_ns(stamp):
    return stamp.sec * 1_000_000_000 + stamp.nanosec


class SetpointSchedule:
    """Setpoints ordered by header stamp; `current(t_ns)` is the newest one due at t_ns.
    A message that fails `validate(msg)` (returns an error string) is reported and dropped."""

    def __init__(self, node, msg_type, topic, validate=None):
        self.node = node
        self.items = []          # (stamp_ns, arrival index, msg), kept sorted
        self._arrivals = 0
        self.validate = validate
        self.topic = topic
        node.subscribe(msg_type, topic, self._on_msg, SETPOINT_QOS)

    def _on_msg(self, msg):
        error = self.validate(msg) if self.validate else None
        if error:
            self.node.diag.report(f'rejected {self.topic}', error)
            return
        self._arrivals += 1
        self.items.append((stamp_ns(msg.header.stamp), self._arrivals, msg))
        self.items.sort(key=lambda item: (item[0], item[1]))

    def current(self, t_ns):
        due = None
        for stamp, _, msg in self.items:
            if stamp > t_ns:
                break
            due = msg
        return due


class ControllerNode(Node):
    def __init__(self, name, default_rate):
        super().__init__(name, parameter_overrides=use_sim_time_override())
        self.rate = declare_checked(self, 'rate', float(default_rate), low=0.0, high=1000.0,
                                    low_open=True)
        self.period_ns = int(round(1e9 / self.rate))
        self.settle = declare_checked(self, 'settle', 0.002, low=0.0, high=1.0)
        self.diag = Diagnostics(self, hardware_id=name)
        self._callbacks_run = 0
        self._handlers, self._inbox, self._arrivals = [], [], 0
        self._pending_tick = None
        self._last_tick = None
        self.create_subscription(Clock, '/clock', self._on_clock, CLOCK_QOS)

    # -- subscriptions: buffered, handed over at the tick in a reproducible order -------------
    def subscribe(self, msg_type, topic, callback, qos=None):
        from vessel_sim.nodes.common import RELIABLE
        index = len(self._handlers)
        self._handlers.append(callback)

        def deferred(msg):
            self._callbacks_run += 1
            self._arrivals += 1
            header = getattr(msg, 'header', None)
            stamp = stamp_ns(header.stamp) if header is not None else 0
            self._inbox.append((stamp, index, self._arrivals, msg))
        return self.create_subscription(msg_type, topic, deferred, qos or RELIABLE)

    def _deliver(self):
        inbox, self._inbox = sorted(self._inbox, key=lambda item: item[:3]), []
        for _, index, _, msg in inbox:
            self._handlers[index](msg)

    def _on_clock(self, msg):
        self._callbacks_run += 1
        t_ns = stamp_ns(msg.clock)
        if t_ns % self.period_ns == 0:
            self._pending_tick = t_ns

    @staticmethod
    def stamp(t_ns):
        return Time(sec=int(t_ns // 1_000_000_000), nanosec=int(t_ns % 1_000_000_000))

    def step(self, t_ns):
        """Compute and publish commands for sim time t_ns."""
        raise NotImplementedError

    def republish(self):
        """Publish the last commands again (the plant's lockstep nudge). Subclasses override."""

    def spin(self):
        executor = SingleThreadedExecutor()
        executor.add_node(self)
        while rclpy.ok():
            executor.spin_once(timeout_sec=0.5)
            if self._pending_tick is None:
                continue
            # Take every message already delivered, then keep taking for `settle` of wall time:
            # DDS does not order delivery across topics, so a sample of step k can land just
            # after that step's /clock (seen under load); the grace period catches it.
            # A spin may run a callback that is not ours (use_sim_time's own /clock
            # subscription), so stop only after a few idle spins past the deadline.
            deadline = time.monotonic() + self.settle
            idle = 0
            while idle < 3:
                before = self._callbacks_run
                executor.spin_once(timeout_sec=max(0.0, deadline - time.monotonic()))
                if self._callbacks_run != before or time.monotonic() < deadline:
                    idle = 0
                else:
                    idle += 1
            t_ns, self._pending_tick = self._pending_tick, None
            self._deliver()
            if t_ns == self._last_tick:
                self.republish()
            else:
                self._last_tick = t_ns
                self.step(t_ns)


def main_for(cls):
    """Console-script entry point for a ControllerNode subclass."""
    def main(args=None):
        run_node(cls, args=args, spin=lambda node: node.spin())
    return main
