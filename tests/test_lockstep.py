"""The lockstep barrier as plain Python (vessel_sim/lockstep): a follower computes a tick only
once it holds every message announced for it, whatever the arrival order; the coordinator
admits participants only when both sides of every link are matched, and a timeout declares
absent the dead participant, not the one blocked behind it."""
import itertools
import random

import pytest

from vessel_sim.lockstep import Announcement, Coordinator, Follower, Ledger, RosterEntry, \
    held_to_the_end

MS = 1_000_000
PLANT, SK, ALLOC, RUNNER = '/rov/plant', '/rov/station_keeping', '/rov/thrust_allocator', \
    '/scenario_runner'
IMU, DVL, POSE, WRENCH, THRUST = '/rov/imu/data', '/rov/dvl', '/rov/setpoint/pose', \
    '/rov/cmd/wrench', '/rov/cmd/thrusters'


def plant_tick(t, lo, counts, roster, final=False):
    outputs = tuple(counts)
    return Announcement(PLANT, 7, coordinator=True, period_ns=10 * MS, inputs=(THRUST,),
                        outputs=outputs, window_start_ns=lo, stamp_ns=t,
                        counts=tuple(counts.values()), final=final, roster=tuple(roster))


ROSTER = [RosterEntry(SK, 1, 0), RosterEntry(ALLOC, 2, 0), RosterEntry(RUNNER, 3, 0)]
RUNNER_HELLO = Announcement(RUNNER, 3, outputs=(POSE,), counts=(1,), ready=True)
ALLOC_HELLO = Announcement(ALLOC, 2, period_ns=100 * MS, inputs=(WRENCH,), outputs=(THRUST,))
SK_HELLO = Announcement(SK, 1, period_ns=100 * MS, inputs=(IMU,), outputs=(WRENCH,))
HEARD = [('ann', RUNNER_HELLO), ('ann', ALLOC_HELLO), ('ann', SK_HELLO)]   # the whole roster


def follower():
    return Follower(SK, 1, [POSE, IMU, DVL], 100 * MS, schedule_inputs=[POSE])


def events_of_first_tick():
    """Everything the station keeping receives for its tick at 0: the plant's samples (IMU and
    DVL at t = 0), the runner's setpoint (stamped 30 s), and the announcements."""
    return [('ann', RUNNER_HELLO), ('ann', ALLOC_HELLO),
            ('ann', plant_tick(0, -1, {IMU: 1, DVL: 1}, ROSTER)),
            ('msg', (IMU, 0, 'imu0')), ('msg', (DVL, 0, 'dvl0')),
            ('msg', (POSE, 30_000 * MS, 'pose'))]


def feed(f, events):
    """Feed events; returns the ticks computed, in order."""
    ticks = []
    for kind, item in events:
        if kind == 'ann':
            f.on_announcement(item)
        else:
            f.on_message(*item)
        while (tick := f.next_tick()) is not None:
            ticks.append(tick)
    return ticks


def test_a_tick_waits_for_every_announced_message_whatever_the_order():
    results = set()
    for order in itertools.permutations(events_of_first_tick()):
        f = follower()
        ticks = feed(f, order)
        assert len(ticks) == 1, order
        t, lo, messages, final = ticks[0]
        results.add((t, lo, tuple(messages), final))
    # one result for all 720 orders, sorted by stamp then input order (the setpoint, stamped
    # 30 s, handed over at once: it takes effect at its stamp)
    assert results == {(0, -100 * MS, ((IMU, 'imu0'), (DVL, 'dvl0'), (POSE, 'pose')), False)}


def test_no_tick_before_the_last_announced_sample_and_none_without_admission():
    f = follower()
    events = events_of_first_tick()
    assert feed(f, events[:-2] + events[-1:]) == []          # the DVL sample is missing
    assert len(feed(f, events[-2:-1])) == 1                   # ... and then it comes
    lone = Follower(SK, 9, [IMU], 100 * MS)                   # another instance: not admitted
    assert feed(lone, events_of_first_tick()[:4]) == []


def test_a_late_sample_changes_nothing_a_missing_setpoint_holds_the_tick():
    f = follower()
    events = events_of_first_tick()
    assert feed(f, events[:5]) == []          # the runner announced one setpoint in total
    assert len(feed(f, events[5:])) == 1


def test_chained_participant_waits_for_its_producers_tick():
    alloc = Follower(ALLOC, 2, [WRENCH], 100 * MS)
    sk_tick = Announcement(SK, 1, period_ns=100 * MS, inputs=(IMU,), outputs=(WRENCH,),
                           window_start_ns=-100 * MS, stamp_ns=0, counts=(1,))
    events = HEARD + [('ann', plant_tick(0, -1, {IMU: 1}, ROSTER))]
    assert feed(alloc, events) == []              # the station keeping has not answered 0
    assert feed(alloc, [('msg', (WRENCH, 0, 'w0'))]) == []     # data, but no announcement
    ticks = feed(alloc, [('ann', sk_tick)])
    assert [(t, m) for t, _, m, _ in ticks] == [(0, [(WRENCH, 'w0')])]


def test_ticks_follow_the_own_period_and_windows_add_up():
    f = Follower(SK, 1, [IMU], 100 * MS)
    samples, announcements = [], []
    for k in range(0, 21):                   # the plant announces every 10 ms; SK ticks at 100
        t = k * 10 * MS
        samples.append(('msg', (IMU, t, f'imu{k}')))
        announcements.append(('ann', plant_tick(t, t - 10 * MS if k else -1, {IMU: 1}, ROSTER)))
    # each topic keeps its own order (one reliable writer), the two topics interleave at random
    rng = random.Random(4)
    events = []
    while samples or announcements:
        source = samples if samples and (not announcements or rng.random() < 0.5) else \
            announcements
        events.append(source.pop(0))
    ticks = feed(f, HEARD + events)
    assert [t for t, *_ in ticks] == [0, 100 * MS, 200 * MS]
    assert [len(m) for _, _, m, _ in ticks] == [1, 10, 10]
    assert [m[0][1] for _, _, m, _ in ticks[1:]] == ['imu1', 'imu11']


def test_joining_mid_run_starts_at_the_admission_tick_and_drops_older_samples():
    f = Follower(ALLOC, 5, [IMU], 100 * MS)
    roster = [RosterEntry(ALLOC, 5, 500 * MS)]
    events = [('msg', (IMU, 350 * MS, 'old')), ('msg', (IMU, 450 * MS, 'new')),
              ('ann', plant_tick(400 * MS, 300 * MS, {IMU: 1}, [])),
              ('ann', plant_tick(500 * MS, 400 * MS, {IMU: 1}, roster))]
    ticks = feed(f, events)
    assert [(t, lo, m) for t, lo, m, _ in ticks] == [(500 * MS, 400 * MS, [(IMU, 'new')])]
    assert f.since() == 500 * MS


def test_the_final_tick_is_flagged():
    f = Follower(SK, 1, [IMU], 100 * MS)
    ticks = feed(f, HEARD + [('ann', plant_tick(0, -1, {IMU: 0}, ROSTER, final=True))])
    assert ticks[0][3] is True


def hello(name, instance, inputs=(), outputs=(), peers=(), ready=True, period=100 * MS):
    return Announcement(name, instance, period_ns=period, inputs=tuple(inputs),
                        outputs=tuple(outputs), peers=tuple(peers), ready=ready)


def coordinator(expected=(SK, ALLOC)):
    return Coordinator(PLANT, 7, [THRUST], [IMU, DVL], 10 * MS, expected)


def test_admission_needs_every_link_known_both_ways_and_ready():
    c = coordinator()
    c.on_announcement(hello(SK, 1, [IMU, DVL], [WRENCH], peers=[PLANT]))
    assert not c.start(True)                                  # the allocator is expected
    c.on_announcement(hello(ALLOC, 2, [WRENCH], [THRUST], peers=[PLANT]))
    assert not c.start(True)                  # they exchange cmd/wrench but do not know each other
    c.on_announcement(hello(SK, 1, [IMU, DVL], [WRENCH], peers=[PLANT, ALLOC]))
    c.on_announcement(hello(ALLOC, 2, [WRENCH], [THRUST], peers=[PLANT, SK], ready=False))
    assert not c.start(True)                                  # not matched yet
    c.on_announcement(hello(ALLOC, 2, [WRENCH], [THRUST], peers=[PLANT, SK]))
    assert not c.start(False)                                 # the plant's own side
    assert c.start(True)
    assert c.roster_entries() == (RosterEntry(SK, 1, 0), RosterEntry(ALLOC, 2, 0))


def test_a_participant_without_links_is_admitted_and_one_joining_late_at_its_next_tick():
    c = coordinator(expected=())
    c.on_announcement(hello('/logger', 3, period=0))
    assert c.start(True)
    c.on_announcement(hello(SK, 1, [IMU], [WRENCH], peers=[PLANT, '/logger']))
    assert c.admit(250 * MS, True) == [SK]
    assert c.roster[SK].since_ns == 300 * MS                  # its own grid: every 100 ms
    assert not c.announces_at(250 * MS) and c.announces_at(300 * MS)


def started(commands=1):
    c = coordinator()
    c.on_announcement(hello(SK, 1, [IMU], [WRENCH], peers=[PLANT, ALLOC]))
    c.on_announcement(hello(ALLOC, 2, [WRENCH], [THRUST], peers=[PLANT, SK]))
    assert c.start(True)
    held = {THRUST: 0}
    return c, held, (lambda topic, lo, hi: held[topic])


def tick(name, instance, inputs, outputs, t, counts, peers=()):
    return Announcement(name, instance, period_ns=100 * MS, inputs=tuple(inputs),
                        outputs=tuple(outputs), window_start_ns=t - 100 * MS, stamp_ns=t,
                        counts=tuple(counts), ready=True, peers=tuple(peers))


def test_the_coordinator_waits_for_every_tick_and_the_commands_announced():
    c, held, count = started()
    assert c.waiting(0, -1, count) == ([SK, ALLOC], [])
    c.on_announcement(tick(SK, 1, [IMU], [WRENCH], 0, [1]))
    c.on_announcement(tick(ALLOC, 2, [WRENCH], [THRUST], 0, [1]))
    assert c.waiting(0, -1, count) == ([], [THRUST])         # announced, not arrived
    held[THRUST] = 1
    assert c.waiting(0, -1, count) == ([], [])
    assert c.waiting(10 * MS, 0, count) == ([], [])           # nobody ticks at 10 ms


def test_a_timeout_declares_the_dead_absent_not_the_blocked():
    c, held, count = started()
    c.on_announcement(tick(SK, 1, [IMU], [WRENCH], 0, [1]))
    late, _ = c.waiting(0, -1, count)
    assert late == [ALLOC]
    assert c.timeout(late) == [ALLOC] and ALLOC not in c.roster
    # the station keeping dead: the allocator, waiting for its wrench, is only blocked
    c, held, count = started()
    late, _ = c.waiting(0, -1, count)
    assert c.timeout(late) == [SK] and ALLOC in c.roster


def test_one_declared_absent_comes_back_only_once_heard_again():
    c, held, count = started()
    c.on_announcement(tick(SK, 1, [IMU], [WRENCH], 0, [1], peers=[PLANT, ALLOC]))
    assert c.timeout(c.waiting(0, -1, count)[0]) == [ALLOC]
    assert c.admit(100 * MS, True) == []            # its last announcement is stale
    c.on_announcement(tick(ALLOC, 2, [WRENCH], [THRUST], 0, [1], peers=[PLANT, SK]))   # again
    assert c.admit(200 * MS, True) == [ALLOC] and c.roster[ALLOC].since_ns == 200 * MS


def test_a_reader_of_all_topics_must_know_every_publisher():
    c = coordinator(expected=(SK, '/recorder'))
    c.on_announcement(hello(SK, 1, [IMU], [WRENCH], peers=[PLANT, '/recorder']))
    c.on_announcement(hello('/recorder', 3, ['*'], [], peers=[PLANT], period=0))
    assert not c.start(True)             # the recorder has not heard of the station keeping
    c.on_announcement(hello('/recorder', 3, ['*', WRENCH], [], peers=[PLANT, SK], period=0))
    assert c.start(True)


@pytest.mark.parametrize('period', [0, -5])
def test_a_follower_needs_a_period(period):
    with pytest.raises(ValueError):
        Follower(SK, 1, [IMU], period)


REC = '/recorder'


def test_the_last_tick_waits_for_the_reader_of_all_topics_only():
    c, held, count = started()
    c.on_announcement(hello(REC, 4, ['*', IMU], [], peers=[PLANT, SK, ALLOC], period=0))
    c.on_announcement(hello(SK, 1, [IMU], [WRENCH], peers=[PLANT, ALLOC, REC]))
    c.on_announcement(hello(ALLOC, 2, [WRENCH], [THRUST], peers=[PLANT, SK, REC]))
    assert c.admit(0, True) == [REC]
    c.on_announcement(tick(SK, 1, [IMU], [WRENCH], 0, [1]))
    c.on_announcement(tick(ALLOC, 2, [WRENCH], [THRUST], 0, [1]))
    held[THRUST] = 1
    assert c.waiting(0, -1, count) == ([], [])                 # not the last tick: not waited
    assert c.waiting(0, -1, count, final=True) == ([REC], [])
    c.on_announcement(Announcement(REC, 4, inputs=('*', IMU), ready=True, stamp_ns=0,
                                   final=True))
    assert c.waiting(0, -1, count, final=True) == ([], [])


def reader_ledger():
    ledger = Ledger(REC)
    for a in (RUNNER_HELLO, ALLOC_HELLO, SK_HELLO):
        ledger.update(a)
    return ledger


def test_the_reader_holds_the_run_once_every_announced_message_has_arrived():
    ledger = reader_ledger()
    roster = ROSTER + [RosterEntry(REC, 4, 0)]
    received = {IMU: 0, WRENCH: 0, THRUST: 0, POSE: 0}
    ledger.update(plant_tick(0, -1, {IMU: 1}, roster))
    ledger.update(plant_tick(0, -1, {IMU: 1}, roster))           # announced again: counted once
    ledger.update(tick(SK, 1, [IMU], [WRENCH], 0, [1]))
    ledger.update(tick(ALLOC, 2, [WRENCH], [THRUST], 0, [1]))
    ledger.update(plant_tick(150 * MS, 0, {IMU: 15}, roster, final=True))
    received.update({IMU: 16, WRENCH: 1, THRUST: 1, POSE: 1})
    assert held_to_the_end(ledger, received) is None            # the 100 ms ticks not heard
    ledger.update(tick(SK, 1, [IMU], [WRENCH], 100 * MS, [1]))
    ledger.update(tick(ALLOC, 2, [WRENCH], [THRUST], 100 * MS, [1]))
    assert held_to_the_end(ledger, received) is None            # two wrenches announced, one held
    received.update({WRENCH: 2, THRUST: 2})
    assert held_to_the_end(ledger, received) == 150 * MS
    received[POSE] = 0
    assert held_to_the_end(ledger, received) is None            # the runner's setpoint


def test_no_last_tick_before_the_coordinator_announces_it():
    ledger = reader_ledger()
    ledger.update(plant_tick(0, -1, {IMU: 1}, ROSTER))
    assert held_to_the_end(ledger, {IMU: 5}) is None


def test_a_reader_too_far_behind_holds_the_tick_until_it_reports_progress():
    c, held, count = started()
    c.on_announcement(hello(REC, 4, ['*', IMU], [], peers=[PLANT, SK, ALLOC], period=0))
    c.on_announcement(hello(SK, 1, [IMU], [WRENCH], peers=[PLANT, ALLOC, REC]))
    c.on_announcement(hello(ALLOC, 2, [WRENCH], [THRUST], peers=[PLANT, SK, REC]))
    assert c.admit(0, True) == [REC]
    lag = c.reader_lag_ns
    assert lag == 100 * 10 * MS                                # 100 of the plant's 10 ms ticks
    assert not c.readers_behind(lag - 10 * MS)
    assert c.readers_behind(lag)                               # it has read nothing yet
    assert c.waiting(lag + 10 * MS, lag, count) == ([REC], [])     # nobody else ticks there
    c.on_announcement(Announcement(REC, 4, inputs=('*', IMU), ready=True, stamp_ns=500 * MS))
    assert not c.readers_behind(lag + 500 * MS)
    assert c.waiting(lag + 490 * MS, lag, count) == ([], [])
    assert c.readers_behind(lag + 510 * MS)
    # progress is not the last tick: that one the reader announces as final
    last = 2 * lag + 10 * MS
    c.on_announcement(Announcement(REC, 4, inputs=('*', IMU), ready=True, stamp_ns=last))
    assert c.waiting(last, lag, count, final=True) == ([REC], [])
    c.on_announcement(Announcement(REC, 4, inputs=('*', IMU), ready=True, stamp_ns=last,
                                   final=True))
    assert c.waiting(last, lag, count, final=True) == ([], [])


def test_a_reader_may_lag_as_far_as_the_coordinator_is_told():
    c = Coordinator(PLANT, 7, [], [IMU], 1, (), reader_lag_ns=1000 * MS)
    c.on_announcement(hello(REC, 4, ['*'], [], peers=[PLANT], period=0))
    assert c.start(True)
    assert not c.readers_behind(1000 * MS - 1) and c.readers_behind(1000 * MS)
