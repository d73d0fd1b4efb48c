"""ROV station keeping law and DVL dead reckoning (vessel_control/laws/station_keeping.py), and
the pure-Python closed loop: ROV model + noisy sensor stand-ins + law + allocator."""
import math
import os

import numpy as np
import pytest

from vessel_control.laws.allocation import ThrustAllocator
from vessel_control.laws.station_keeping import DeadReckoning, NavState, Setpoint, \
    StationKeepingLaw, gains_for_rate
from vessel_sim.config import load_vessel_config
from vessel_sim.environment.world import Environment
from vessel_sim.models.base import rk4_step, wrap_angle
from vessel_sim.models.rov import RovModel

PARAMS = os.path.join(os.path.dirname(__file__), '..', 'ros_ws', 'src', 'vessel_sim', 'params',
                      'rov.yaml')
INERTIA = (105.0, 130.0, 140.0, 12.0)
RATE = (0.5, 0.5, 0.5, 0.8)
LIMIT = (80.0, 80.0, 40.0, 20.0)


def nav(north=0.0, east=0.0, depth=5.0, heading=0.0, velocity=(0.0, 0.0, 0.0), rate=0.0):
    return NavState(north, east, depth, heading, np.array(velocity, dtype=float), rate, True)


def test_gains_put_all_three_poles_at_minus_a():
    k1, k2, ki = gains_for_rate(0.7)
    roots = np.roots([1.0, k2, k1, ki])
    assert roots == pytest.approx(np.full(3, -0.7), abs=1e-4)


def test_heading_error_is_wrapped_the_short_way_round():
    law = StationKeepingLaw(INERTIA, RATE, LIMIT)
    sp = Setpoint(0.0, 0.0, 5.0, math.radians(1.0))
    tau = law.update(0.0, nav(heading=math.radians(359.0)), sp)
    k1 = gains_for_rate(RATE[3])[0]
    # 2 deg to turn to starboard: positive yaw moment I_r k1 * 2 deg, not a 358 deg turn
    assert tau[3] == pytest.approx(INERTIA[3] * k1 * math.radians(2.0), rel=1e-9)


def test_position_error_is_resolved_in_body_axes():
    law = StationKeepingLaw(INERTIA, RATE, LIMIT)
    k1 = gains_for_rate(RATE[0])[0]
    # heading east, 1 m north of the setpoint: go south = to starboard (+Y), no surge
    tau = law.update(0.0, nav(north=1.0, heading=math.pi / 2), Setpoint(0.0, 0.0, 5.0, math.pi / 2))
    assert tau[0] == pytest.approx(0.0, abs=1e-9)
    assert tau[1] == pytest.approx(INERTIA[1] * k1, rel=1e-9)
    # 0.5 m too shallow: push down (+Z in FRD)
    tau = law.update(0.0, nav(depth=4.5), Setpoint(0.0, 0.0, 5.0, 0.0))
    assert tau[2] == pytest.approx(INERTIA[2] * k1 * 0.5, rel=1e-9)


def test_integral_action_removes_a_constant_disturbance_offset():
    # Double integrator per axis with a constant disturbance force: the law drives the error to
    # zero and its integral converges to the disturbance.
    law = StationKeepingLaw(INERTIA, RATE, LIMIT)
    m = np.array(INERTIA)
    disturbance = np.array([20.0, -40.0, -4.9, 3.0])
    pos, vel, dt = np.zeros(4), np.zeros(4), 0.01
    sp = Setpoint(0.0, 0.0, 0.0, 0.0)
    for k in range(6000):
        tau = law.update(k * dt, nav(pos[0], pos[1], pos[2], pos[3], vel[0:3], vel[3]), sp)
        vel += dt * (tau + disturbance) / m
        pos += dt * vel
    assert np.abs(pos).max() < 1e-3
    assert tau == pytest.approx(-disturbance, abs=0.05)


def test_integral_contribution_is_bounded():
    law = StationKeepingLaw(INERTIA, RATE, LIMIT)
    sp = Setpoint(0.0, 0.0, 5.0, 0.0)
    for k in range(2000):
        tau = law.update(0.1 * k, nav(north=-10.0, velocity=(0.0, 0.0, 0.0)), sp)
    k1 = gains_for_rate(RATE[0])[0]
    assert tau[0] == pytest.approx(INERTIA[0] * k1 * 10.0 + LIMIT[0], rel=0.2)


def test_invalid_gains_refused():
    with pytest.raises(ValueError):
        StationKeepingLaw(INERTIA, (0.5, -0.5, 0.5, 0.5), LIMIT)
    with pytest.raises(ValueError):
        StationKeepingLaw((105.0, np.nan, 140.0, 12.0), RATE, LIMIT)


def test_depth_from_absolute_pressure():
    dr = DeadReckoning(water_density=1025.0, gravity=9.80665, atmospheric_pressure=101325.0)
    dr.pressure(0.0, Environment({}).pressure(5.0))
    assert dr.state(0.0).depth == pytest.approx(5.0, abs=1e-9)


def test_dead_reckoning_integrates_body_velocity_in_ned():
    dr = DeadReckoning()
    heading = math.radians(60.0)
    for k in range(101):
        t = 0.1 * k
        dr.imu(t, 0.0, 0.0, heading, (0.0, 0.0, 0.0))
        dr.dvl(t, (0.5, -0.2, 0.0))
    s = dr.state(10.0)
    c, sn = math.cos(heading), math.sin(heading)
    assert s.north == pytest.approx(10.0 * (0.5 * c + 0.2 * sn), rel=1e-9)
    assert s.east == pytest.approx(10.0 * (0.5 * sn - 0.2 * c), rel=1e-9)
    assert s.dvl_valid


def test_position_held_when_the_dvl_is_silent():
    dr = DeadReckoning(dvl_timeout=1.0)
    dr.imu(0.0, 0.0, 0.0, 0.0, (0.0, 0.0, 0.0))
    dr.dvl(0.0, (1.0, 0.0, 0.0))
    s = dr.state(5.0)
    assert s.north == pytest.approx(1.0) and not s.dvl_valid
    assert s.velocity == pytest.approx([0.0, 0.0, 0.0])


def test_complementary_filter_smooths_compass_noise():
    rng = np.random.default_rng(4)
    sigma, rate, dt = math.radians(3.0), 0.05, 0.02
    fused, raw = DeadReckoning(heading_crossover=0.2), DeadReckoning()
    err_fused, err_raw = [], []
    for k in range(5000):
        t = k * dt
        truth = 1.0 + rate * t
        compass = truth + sigma * rng.normal()
        gyro = (0.0, 0.0, rate + 0.002 * rng.normal())
        fused.imu(t, 0.0, 0.0, compass, gyro)
        raw.imu(t, 0.0, 0.0, compass, gyro)
        if t > 20.0:
            err_fused.append(wrap_angle(fused.state(t).heading - truth))
            err_raw.append(wrap_angle(raw.state(t).heading - truth))
    assert np.std(err_raw) == pytest.approx(sigma, rel=0.1)
    assert np.std(err_fused) < 0.3 * sigma
    assert abs(np.mean(err_fused)) < 0.1 * sigma


def closed_loop(seed=7, duration=120.0):
    """Model at 100 Hz, controller 10 Hz, DVL 5 Hz; noisy stand-ins of the emulated sensors."""
    params = load_vessel_config('rov', path=PARAMS)['model']
    model = RovModel(params)
    env = Environment({'current': {'speed': 0.3, 'direction': math.pi / 2}, 'seabed_depth': 15})
    alloc = ThrustAllocator(model.configuration, model.thrust_min, model.thrust_max)
    law = StationKeepingLaw(INERTIA, RATE, LIMIT)
    dr = DeadReckoning(heading_crossover=0.2)
    rng = np.random.default_rng(seed)
    sp = Setpoint(0.0, 0.0, 5.0, 0.0)
    x = model.initial_state({'down': 5.0})
    cmd = {'thrusters': np.zeros(4)}
    dt, scale, log = 0.01, 1.0, []
    for k in range(int(round(duration / dt))):
        t = k * dt
        if k % 10 == 0:
            truth = model.truth(t, x, cmd, env)
            dr.imu(t, truth.euler[0] + math.radians(0.2) * rng.normal(),
                   truth.euler[1] + math.radians(0.2) * rng.normal(),
                   truth.euler[2] + math.radians(0.5) * rng.normal(),
                   truth.angular_velocity + 0.002 * rng.normal(size=3))
            dr.pressure(t, env.pressure(truth.position[2]) + 50.0 * rng.normal())
            if k % 20 == 0:
                dr.dvl(t, truth.velocity + 0.003 * rng.normal(size=3))
            result = alloc.update(t, law.update(t, dr.state(t), sp, scale))
            scale = result.scale
            cmd = {'thrusters': result.thrust}
            log.append((t, x[0], x[1], x[2], wrap_angle(x[5]), result.saturated))
        x = rk4_step(model, t, x, cmd, env, dt)
    return np.array(log)


def test_closed_loop_holds_station_against_a_cross_current():
    log = closed_loop()
    after = log[log[:, 0] >= 30.0]
    horizontal = np.hypot(after[:, 1], after[:, 2])
    position = np.sqrt(horizontal ** 2 + (after[:, 3] - 5.0) ** 2)
    assert position.max() < 0.5
    assert np.degrees(np.abs(after[:, 4])).max() < 5.0
    # the current really pushed: the vehicle was displaced at the start
    assert np.hypot(log[:, 1], log[:, 2]).max() > 0.05
