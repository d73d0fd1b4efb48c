"""Player node: republish a bag onto its topics at the recorded timing, with /clock from bag time.

    ros2 run vessel_sim player BAG [--rate 2.0] [--start-offset S] [--duration S]
        [--topics /a /b] [--regex RE] [--exclude RE] [--remap /a:=/b ...] [--loop]
        [--start-paused] [--clock-rate HZ] [--delay S] [--wait-for TOPIC ...]
        [--lockstep [TOPIC ...] --participants NAME ... [--lockstep-period S]]

BAG is a bag directory or an .mcap file, written by this project's recorder or by any other
rosbag2-compatible tool (rosbag2, rosbags, mcap-ros2). Messages are republished as recorded
(serialized bytes, stamps untouched), in log-time order, with QoS adapted to the recorded offers.
/clock: the bag's own /clock messages when it has them, else ticks at --clock-rate Hz (default
100) on exact multiples of the period. Pause/resume: services ~/set_paused (std_srvs/SetBool),
~/pause and ~/resume (std_srvs/Trigger); each pause is logged with the bag time it holds. A
truncated or damaged bag is reported (one line per problem, naming the file) and what can be
read is still played; the exit code is then 1.
--lockstep makes playback deterministic for a node under test (scripts/replay controller): the
player coordinates the lockstep barrier of docs/lockstep.md as the plant does. It starts once the
`--participants` (fully qualified node names, e.g. /rov/station_keeping /recorder) are ready, and
after each of their ticks announces what it has played and waits until they have answered. A
node that does not take part in the barrier can still be driven in the compatibility mode: the
TOPICs after --lockstep are its answers, waited for at every --lockstep-period of bag time until
one stamped at the tick has come (not exact).
"""
import argparse
import sys
import time

import rclpy
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from std_srvs.srv import SetBool, Trigger

from ..bag.playback import PlaybackClock, parse_remaps, schedule, select_topics
from ..bag.reader import Bag, BagReadError
from ..bag.stamps import cdr_stamp_ns
from ..runtime import convert
from .barrier import Barrier, Outside
from .common import CLOCK_QOS, make_executor, run
from .coordinator_link import CoordinatorLink
from .recorder import message_class

PROG = 'player'
READER_LAG_NS = 1_000_000_000


def parse_args(argv):
    p = argparse.ArgumentParser(prog=PROG, description='Play a rosbag2 MCAP bag.')
    p.add_argument('bag')
    p.add_argument('--rate', type=float, default=1.0, help='playback rate factor (> 0)')
    p.add_argument('--start-offset', type=float, default=0.0, help='[s] after the bag start')
    p.add_argument('--duration', type=float, default=None, help='[s] of bag time to play')
    p.add_argument('--topics', nargs='+', default=None, help='play only these topics')
    p.add_argument('--regex', default=None, help='play topics matching this expression')
    p.add_argument('--exclude', default=None, help='leave out topics matching this expression')
    p.add_argument('--remap', nargs='+', default=[], help='FROM:=TO topic renames')
    p.add_argument('--loop', action='store_true')
    p.add_argument('--start-paused', action='store_true')
    p.add_argument('--clock-rate', type=float, default=100.0,
                   help='[Hz] of generated /clock when the bag has none (0: no /clock)')
    p.add_argument('--delay', type=float, default=0.0, help='[s] wall time before playing')
    p.add_argument('--lockstep', nargs='*', default=None, metavar='TOPIC',
                   help='coordinate the lockstep barrier with the --participants; TOPICs: '
                        'answers of a node outside the barrier (compatibility mode)')
    p.add_argument('--participants', nargs='+', default=[], metavar='NAME',
                   help='fully qualified names of the lockstep participants to wait for')
    p.add_argument('--lockstep-period', type=float, default=0.1,
                   help='[s] of bag time between compatibility-mode waits')
    p.add_argument('--lockstep-timeout', type=float, default=5.0, help='[s] wall time')
    p.add_argument('--wait-for', nargs='+', default=[], metavar='TOPIC',
                   help='wait (up to 30 s) until each of these output topics has a subscriber')
    p.add_argument('--wait-count', type=int, default=1, metavar='N',
                   help='with --wait-for: until each has N matched subscribers')
    args = p.parse_args(argv)
    if not args.rate > 0.0:
        p.error(f'--rate must be > 0 (got {args.rate})')
    if args.start_offset < 0.0 or (args.duration is not None and args.duration < 0.0):
        p.error('--start-offset and --duration must be >= 0')
    if args.clock_rate < 0.0:
        p.error('--clock-rate must be >= 0')
    if not args.lockstep_period > 0.0 or not args.lockstep_timeout > 0.0:
        p.error('--lockstep-period and --lockstep-timeout must be > 0')
    if args.participants and args.lockstep is None:
        p.error('--participants needs --lockstep')
    try:
        args.remap = parse_remaps(args.remap)
    except ValueError as err:
        p.error(str(err))
    return args


def publisher_qos(topic):
    """QoS offered to subscribers, adapted to what was recorded (rosbag2's rule)."""
    offers = topic.qos
    reliable = not offers or all(q.get('reliability') == 'reliable' for q in offers)
    latched = bool(offers) and all(q.get('durability') == 'transient_local' for q in offers)
    depth = max([10] + [int(q.get('depth', 0)) for q in offers])
    if latched:       # late joiners get every recorded sample of a latched topic
        depth = max(depth, min(topic.count, 1000))
    return QoSProfile(
        depth=depth, history=HistoryPolicy.KEEP_LAST,
        reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE)


class Player(Node):
    def __init__(self, bag, args):
        super().__init__('player')
        self.bag, self.args = bag, args
        self.pubs = {}
        for name in select_topics(sorted(bag.topics), args.topics, args.regex, args.exclude):
            topic = bag.topics[name]
            try:
                cls = message_class(topic.type)
            except (ImportError, AttributeError, ValueError) as err:
                self.get_logger().error(f'cannot play {name}: type {topic.type} is not '
                                        f'installed ({err})')
                continue
            self.pubs[name] = self.create_publisher(cls, args.remap.get(name, name),
                                                    publisher_qos(topic))
        self.clock_pub = None
        period = 0
        if '/clock' not in self.pubs and args.clock_rate > 0.0:
            self.clock_pub = self.create_publisher(Clock, '/clock', CLOCK_QOS)
            period = int(round(1e9 / args.clock_rate))
        self.clock_period_ns = period
        self.create_service(SetBool, '~/set_paused', self._set_paused)
        self.create_service(Trigger, '~/pause', lambda req, res: self._trigger(True, res))
        self.create_service(Trigger, '~/resume', lambda req, res: self._trigger(False, res))
        self.timeline = None
        self.paused_request = args.start_paused
        self.played = 0
        self.answered = {}           # compatibility answer topic -> newest stamp received
        self.lockstep_period_ns = int(round(args.lockstep_period * 1e9))
        for topic in args.lockstep or []:
            self._answer_subscription(topic)
        self.outside = Outside({topic: (lambda topic=topic: self.answered[topic])
                                for topic in self.answered}) if self.answered else None
        self.links = self._links(args.participants) if args.lockstep is not None else []
        self.barrier = Barrier(self.links, args.lockstep_timeout,
                               lambda where, text, t_ns: self.get_logger().warning(
                                   f'lockstep: {text}'), nudge=self._publish_clock)

    def _links(self, participants):
        """One coordinator per namespace of the participants (a global one, e.g. /recorder,
        takes part in each)."""
        outputs = {p.topic_name: p for p in self.pubs.values()}
        if self.clock_pub is not None:
            outputs['/clock'] = self.clock_pub
        spaces = sorted({n.rsplit('/', 1)[0] for n in participants if n.count('/') > 1}) or ['']
        links = []
        for ns in spaces:
            expected = [n for n in participants if n.startswith(ns + '/') or n.count('/') == 1]
            # period 1 ns: the player's ticks are wherever a participant has one; a recorder
            # may fall 1 s of bag time behind (at most a few hundred samples per topic)
            links.append(CoordinatorLink(self, outputs, {}, 1, expected, lambda *_: 0,
                                         namespace=ns, reader_lag_ns=READER_LAG_NS))
        return links

    def _close_tick(self, executor, t_ns, final=False):
        """Announce tick t_ns and wait until the participants ticking there have answered."""
        for link in self.links:
            link.tick(t_ns, final)
        self.barrier.wait(executor, t_ns, self.links)

    def _answer_subscription(self, topic):
        type_name = self.bag.topics[topic].type if topic in self.bag.topics else None
        if type_name is None:
            raise BagReadError(f'--lockstep {topic}: not a topic of the bag, its type unknown')
        self.answered[topic] = -1

        def on_answer(data):
            stamp = cdr_stamp_ns(data)
            if stamp is not None:
                self.answered[topic] = max(self.answered[topic], stamp)
        qos = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                         history=HistoryPolicy.KEEP_LAST)
        self.create_subscription(message_class(type_name), topic, on_answer, qos, raw=True)

    def _wait_answers(self, executor, t_ns):
        """Compatibility mode: at each --lockstep-period of bag time, until every --lockstep
        topic has answered tick t_ns (or the timeout)."""
        if self.outside is not None and t_ns % self.lockstep_period_ns == 0:
            self.barrier.wait(executor, t_ns, [], self.outside)

    def _publish_clock(self, t_ns):
        (self.clock_pub or self.pubs['/clock']).publish(convert.clock(t_ns).data)

    # -- pause / resume ------------------------------------------------------------------------
    def _apply_pause(self, pause):
        self.paused_request = pause
        if self.timeline is not None:
            (self.timeline.pause if pause else self.timeline.resume)(time.monotonic())

    def _set_paused(self, request, response):
        self._apply_pause(bool(request.data))
        response.success, response.message = True, 'paused' if request.data else 'playing'
        return response

    def _trigger(self, pause, response):
        self._apply_pause(pause)
        response.success, response.message = True, 'paused' if pause else 'playing'
        return response

    # -- playback ------------------------------------------------------------------------------
    def wait_for_subscribers(self, executor, topics, count=1, timeout=30.0):
        """Until each topic has `count` subscribers, matched to our publisher where we have one
        (discovery alone is not enough: a sample sent before the match is lost)."""
        ours = {pub.topic_name: pub for pub in [*self.pubs.values(), self.clock_pub] if pub}

        def matched(topic):
            pub = ours.get(topic)
            return pub.get_subscription_count() if pub else self.count_subscribers(topic)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if all(matched(t) >= count for t in topics):
                return True
            executor.spin_once(timeout_sec=0.05)
        return False

    def play(self, executor):
        bag, args = self.bag, self.args
        if not self.pubs or bag.start_ns is None:
            self.get_logger().warning('nothing to play')
            return
        start = bag.start_ns + int(round(args.start_offset * 1e9))
        stop = bag.end_ns if args.duration is None else \
            min(bag.end_ns, start + int(round(args.duration * 1e9)))
        if args.delay > 0.0:
            self._idle(executor, time.monotonic() + args.delay)
        if self.links:
            self.barrier.start(executor, 30.0, lambda text: self.get_logger().warning(
                f'lockstep: {text}'))
        self.timeline = PlaybackClock(args.rate, start, time.monotonic(),
                                      paused=self.paused_request)
        tick = None            # a lockstep tick played, announced once its time is complete
        while rclpy.ok():
            for t_ns, topic, data in schedule(bag.messages(list(self.pubs)), start, stop,
                                              self.clock_period_ns):
                if tick is not None and t_ns > tick:
                    self._close_tick(executor, tick)
                    tick = None
                self._wait_until(executor, t_ns)
                if topic is None:
                    self._publish_clock(t_ns)
                else:
                    self.pubs[topic].publish(data)
                    self.played += 1
                for link in self.links:
                    link.count(self.pubs[topic].topic_name if topic else '/clock')
                if topic is None or topic == '/clock':
                    if any(link.coordinator.announces_at(t_ns) or
                           link.coordinator.readers_behind(t_ns) for link in self.links):
                        tick = t_ns
                    self._wait_answers(executor, t_ns)
            if not args.loop or self.links:
                break
            self.timeline.restart(start, time.monotonic())
        if tick is not None:
            self._close_tick(executor, tick, final=True)    # a recorder in lockstep holds all
        elif not self.links:
            self.flush()

    def flush(self, timeout=2.0):
        """Before exiting, let reliable subscribers acknowledge the last messages (outside
        lockstep nobody tells what they hold)."""
        pubs = list(self.pubs.values()) + ([self.clock_pub] if self.clock_pub else [])
        for pub in pubs:
            pub.wait_for_all_acked(Duration(seconds=timeout))

    def _idle(self, executor, until):
        while time.monotonic() < until:
            executor.spin_once(timeout_sec=min(0.05, max(0.0, until - time.monotonic())))

    def _wait_until(self, executor, t_ns):
        held = False
        while True:
            due = self.timeline.wall_due(t_ns)
            if due is None:                         # paused
                if not held:
                    self.get_logger().info(f'paused at {t_ns * 1e-9:.3f} s of bag time')
                    held = True
                executor.spin_once(timeout_sec=0.05)
                continue
            remaining = due - time.monotonic()
            if remaining <= 0.0:
                if self.played % 200 == 0:          # keep services responsive under load
                    executor.spin_once(timeout_sec=0.0)
                return
            executor.spin_once(timeout_sec=min(remaining, 0.05))


def split_ros_args(argv):
    """(own arguments, argv for rclpy): only the --ros-args ... [--] section goes to rcl, so
    our FROM:=TO remaps are not taken for (deprecated) global ROS remap rules."""
    if '--ros-args' not in argv:
        return argv[1:], argv[:1]
    i = argv.index('--ros-args')
    end = argv.index('--', i) if '--' in argv[i:] else len(argv)
    return argv[1:i] + argv[end + 1:], argv[:1] + argv[i:end]


def main(argv=None):
    argv = sys.argv if argv is None else argv
    own, ros_argv = split_ros_args(argv)
    args = parse_args(own)
    try:
        bag = Bag(args.bag)
    except BagReadError as err:
        print(f'{PROG}: {err}', file=sys.stderr)
        sys.exit(1)
    for problem in bag.problems:
        print(f'{PROG}: {problem}', file=sys.stderr)
    reported = len(bag.problems)

    def play(node):
        executor = make_executor()
        executor.add_node(node)
        if args.wait_for and not node.wait_for_subscribers(executor, args.wait_for,
                                                            args.wait_count):
            print(f'{PROG}: not {args.wait_count} subscriber(s) on each of '
                  f'{" ".join(args.wait_for)} after 30 s; playing',
                  file=sys.stderr)
        node.play(executor)

    code = run(lambda: Player(bag, args), args=ros_argv, spin=play, errors={BagReadError: 2},
               prog=PROG)
    for problem in bag.problems[reported:]:    # found while playing
        print(f'{PROG}: {problem}', file=sys.stderr)
    sys.exit(1 if bag.problems and code == 0 else code)


if __name__ == '__main__':
    main()
