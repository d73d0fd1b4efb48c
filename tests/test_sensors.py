"""Sensor emulation: IMU, pressure, DVL against their configured models; seeding, dropouts,
faults and configuration errors of the factory."""
import math
import os

import numpy as np
import pytest

from vessel_sim.config import load_vessel_config
from vessel_sim.environment.world import Environment
from vessel_sim.parameters import ParameterError
from vessel_sim.sensors.factory import make_sensors

from sensor_truth import DEG, G, truth


def one(config, seed=0, name='s'):
    return make_sensors({name: config}, seed)[name]


ENV = Environment({'seabed_depth': 15.0})


# ---- IMU -------------------------------------------------------------------------------------

def test_imu_at_rest_statistics_and_covariance():
    imu = one({'type': 'imu', 'rate': 100, 'gyro': {'density': 3.394e-4},
               'accelerometer': {'density': 0.004}})
    n = 10000
    samples = [imu.sample(truth(t=k * 0.01), ENV) for k in range(n)]
    acc = np.array([m.linear_acceleration for m in samples])
    gyr = np.array([m.angular_velocity for m in samples])
    sa, sg = 0.004 / math.sqrt(0.01), 3.394e-4 / math.sqrt(0.01)
    assert np.all(np.abs(acc.mean(axis=0) - [0, 0, -G]) < 4 * sa / math.sqrt(n))
    assert np.all(np.abs(acc.std(axis=0) / sa - 1) < 5 / math.sqrt(2 * n))
    assert np.all(np.abs(gyr.std(axis=0) / sg - 1) < 5 / math.sqrt(2 * n))
    np.testing.assert_allclose(samples[0].linear_acceleration_variance, sa ** 2)
    np.testing.assert_allclose(samples[0].angular_velocity_variance, sg ** 2)
    assert samples[0].orientation_variance[0] == -1.0      # no orientation source configured


def test_imu_without_gyro_marks_rates_unavailable():
    m = one({'type': 'imu', 'accelerometer': {}}).sample(truth(), ENV)
    assert m.angular_velocity_variance[0] == -1.0
    np.testing.assert_allclose(m.linear_acceleration, [0, 0, -G])


def test_accelerometer_lever_arm():
    r, wz, wdot = 0.8, 0.5, 0.2
    imu = one({'type': 'imu', 'position': [r, 0.0, 0.0], 'accelerometer': {}})
    m = imu.sample(truth(rates=(0, 0, wz), extra={'angular_acceleration': np.array([0, 0, wdot])}),
                   ENV)
    # centripetal -w^2 r along x, tangential wdot r along y
    np.testing.assert_allclose(m.linear_acceleration, [-wz ** 2 * r, wdot * r, -G], atol=1e-12)


def test_accelerometer_lever_arm_finite_difference_of_rates():
    imu = one({'type': 'imu', 'rate': 100, 'position': [1.0, 0.0, 0.0], 'accelerometer': {}})
    imu.sample(truth(t=0.0, rates=(0, 0, 0.0)), ENV)
    m = imu.sample(truth(t=0.01, rates=(0, 0, 0.01)), ENV)      # wdot = 1 rad/s^2
    np.testing.assert_allclose(m.linear_acceleration[1], 1.0, rtol=1e-9)


ROV_ORIENTATION = {'attitude': {'source': 'inclinometer', 'range': 15 * DEG},
                   'heading': {'max_tilt': 20 * DEG}}


def test_inclinometer_reads_tilt_and_saturates_at_its_range():
    imu = one({'type': 'imu', **ROV_ORIENTATION})
    m = imu.sample(truth(euler=(10 * DEG, -5 * DEG, 1.0)), ENV)
    np.testing.assert_allclose(m.orientation, [10 * DEG, -5 * DEG, 1.0], atol=1e-12)
    m = imu.sample(truth(euler=(17 * DEG, -18 * DEG, 1.0)), ENV)
    np.testing.assert_allclose(m.orientation[0:2], [15 * DEG, -15 * DEG], atol=1e-12)


def test_inclinometer_is_gravity_referenced():
    # a forward acceleration a reads as a pitch of atan(a / g) on a level vehicle
    imu = one({'type': 'imu', **ROV_ORIENTATION})
    tr = truth()
    tr.specific_force = np.array([0.5, 0.0, -G])
    assert imu.sample(tr, ENV).orientation[1] == pytest.approx(math.atan2(0.5, G))


def test_compass_invalid_beyond_max_tilt():
    imu = one({'type': 'imu', **ROV_ORIENTATION})
    assert imu.sample(truth(euler=(14 * DEG, 13 * DEG, 0.3)), ENV).orientation_variance[0] >= 0
    assert imu.sample(truth(euler=(16 * DEG, 14 * DEG, 0.3)), ENV).orientation_variance[0] == -1


def test_orientation_accuracy_statistics_and_heading_wrap():
    imu = one({'type': 'imu', 'attitude': {'accuracy': 2 * DEG, 'range': 15 * DEG},
               'heading': {'accuracy': 5 * DEG, 'max_tilt': 20 * DEG}}, seed=3)
    n = 10000
    heading = 359.0 * DEG
    o = np.array([imu.sample(truth(t=k * 0.01, euler=(0, 0, heading)), ENV).orientation
                  for k in range(n)])
    assert np.all((o[:, 2] >= 0) & (o[:, 2] < 2 * math.pi))
    err = (o[:, 2] - heading + math.pi) % (2 * math.pi) - math.pi
    assert abs(err.std() / (2.5 * DEG) - 1) < 5 / math.sqrt(2 * n)
    assert abs(o[:, 0].std() / (1.0 * DEG) - 1) < 5 / math.sqrt(2 * n)
    m = imu.sample(truth(), ENV)
    np.testing.assert_allclose(m.orientation_variance, [DEG ** 2, DEG ** 2, (2.5 * DEG) ** 2])


def test_vertical_gyro_uses_true_attitude():
    imu = one({'type': 'imu', 'attitude': {'source': 'vertical_gyro'}})
    tr = truth(euler=(0.3, 0.1, 0.0))
    tr.specific_force = np.array([3.0, 0.0, -G])          # accelerations do not disturb it
    np.testing.assert_allclose(imu.sample(tr, ENV).orientation, [0.3, 0.1, 0.0])
    assert imu.sample(tr, ENV).orientation_variance[2] == -1     # no heading sensor


# ---- pressure -------------------------------------------------------------------------------

PSI = 6894.757293168


def test_pressure_is_absolute_at_depth():
    s = one({'type': 'pressure', 'full_scale': 300 * PSI})
    m = s.sample(truth(position=(0, 0, 10.0)), ENV)
    assert m.pressure == pytest.approx(101325.0 + 1025.0 * 9.80665 * 10.0, abs=1e-6)


def test_pressure_accuracy_of_full_scale_and_quantisation():
    fs, q = 300 * PSI, 31.56
    s = one({'type': 'pressure', 'rate': 10, 'full_scale': fs, 'accuracy': 0.005, 'quantum': q})
    n = 10000
    p = np.array([s.sample(truth(t=k * 0.1, position=(0, 0, 10.0)), ENV).pressure
                  for k in range(n)])
    sigma = 0.0025 * fs
    assert abs(p.mean() - (101325.0 + 1025.0 * G * 10.0)) < 4 * sigma / math.sqrt(n)
    assert abs(p.std() / sigma - 1) < 5 / math.sqrt(2 * n)
    np.testing.assert_allclose(p / q, np.round(p / q), atol=1e-6)
    assert s.sample(truth(), ENV).variance == pytest.approx(sigma ** 2 + q ** 2 / 12)


def test_pressure_saturates_at_full_scale_and_uses_the_lever_arm():
    fs = 300 * PSI
    s = one({'type': 'pressure', 'full_scale': fs})
    assert s.sample(truth(position=(0, 0, 250.0)), ENV).pressure == fs
    s = one({'type': 'pressure', 'full_scale': fs, 'position': [0.5, 0.0, 0.0]})
    m = s.sample(truth(position=(0, 0, 10.0), euler=(0, 30 * DEG, 0)), ENV)   # bow up: higher
    assert m.pressure == pytest.approx(101325.0 + 1025.0 * G * (10.0 - 0.25), abs=1e-6)


# ---- DVL ------------------------------------------------------------------------------------

DVL = {'type': 'dvl', 'rate': 5, 'min_altitude': 1.0, 'max_altitude': 200.0,
       'altitude_topic': 'altitude'}


def test_dvl_loses_bottom_lock_outside_its_altitude_range_and_regains_it():
    dvl = one(DVL)
    deep = Environment({'seabed_depth': 300.0})
    at = [(ENV, 5.0, True), (ENV, 14.5, False), (ENV, 10.0, True), (deep, 50.0, False),
          (deep, 150.0, True)]
    for k, (env, depth, locked) in enumerate(at):
        m = dvl.sample(truth(t=0.2 * k, position=(0, 0, depth), velocity=(0.4, 0.1, 0)), env)
        assert m.bottom_lock is locked, (depth, env.seabed_depth)
        if locked:
            np.testing.assert_allclose(m.velocity, [0.4, 0.1, 0.0])
            assert m.altitude == pytest.approx(env.seabed_depth - depth)
        else:
            assert np.all(m.variance == -1) and np.all(np.isnan(m.velocity))
    assert dvl.sample(truth(position=(0, 0, 14.5)), ENV).altitude == -math.inf
    assert dvl.sample(truth(position=(0, 0, 50.0)), deep).altitude == math.inf
    r = dvl.altitude_range(dvl.sample(truth(position=(0, 0, 5.0)), ENV))
    assert (r.range, r.min_range, r.max_range) == (10.0, 1.0, 200.0)


def test_dvl_precision_grows_with_speed():
    cfg = dict(DVL, velocity={'precision': 0.003, 'precision_speed': 1.0,
                              'precision_floor': 0.001})
    dvl = one(cfg, seed=7)
    n = 8000
    for speed, sigma in ((1.0, 0.003), (0.25, 0.0015)):
        v = np.array([dvl.sample(truth(t=k * 0.2, velocity=(speed, 0, 0)), ENV).velocity
                      for k in range(n)])
        assert np.all(np.abs(v.std(axis=0) / sigma - 1) < 5 / math.sqrt(2 * n)), speed
        m = dvl.sample(truth(velocity=(speed, 0, 0)), ENV)
        np.testing.assert_allclose(m.variance, sigma ** 2)


def test_dvl_scale_error_statistics_over_units():
    # one scale factor per unit and axis, N(1, 0.002^2): the +-0.4 % accuracy as 2 sigma
    ratios = np.array([one(dict(DVL, velocity={'scale_error': 0.002}), seed=s)
                       .sample(truth(velocity=(1.0, 1.0, 1.0)), ENV).velocity
                       for s in range(1500)]).ravel()
    assert abs(ratios.mean() - 1.0) < 4 * 0.002 / math.sqrt(ratios.size)
    assert abs(ratios.std() / 0.002 - 1) < 5 / math.sqrt(2 * ratios.size)


def test_dvl_lever_arm_and_tilted_altitude():
    dvl = one(dict(DVL, position=[0.0, 0.0, 0.25]))
    m = dvl.sample(truth(position=(0, 0, 5.0), euler=(20 * DEG, 0, 0), rates=(0.1, 0, 0)), ENV)
    np.testing.assert_allclose(m.velocity, [0.0, -0.025, 0.0], atol=1e-12)     # w x r
    down = 5.0 + 0.25 * math.cos(20 * DEG)
    assert m.altitude == pytest.approx((15.0 - down) / math.cos(20 * DEG))


def test_water_track_speed_log_measures_surge_through_water():
    log = one({'type': 'dvl', 'mode': 'water', 'axes': 'x'})
    m = log.sample(truth(velocity=(5.0, 0.3, 0), water=(4.2, -0.1, 0)), ENV)
    assert m.bottom_lock and m.altitude == math.inf
    np.testing.assert_allclose(m.velocity, [4.2, 0.0, 0.0])
    np.testing.assert_array_equal(m.variance[1:], [-1.0, -1.0])


# ---- seeding, dropouts, faults ----------------------------------------------------------------

NOISY = {'imu': {'type': 'imu', 'gyro': {'density': 1e-3, 'bias_walk': 1e-4}},
         'pressure': {'type': 'pressure', 'full_scale': 2e6, 'accuracy': 0.005}}


def series(sensors, name, n=50):
    out = []
    for k in range(n):
        m = sensors[name].sample(truth(t=k * sensors[name].period), ENV)
        out.append(m.angular_velocity if name == 'imu' else m.pressure)
    return np.array(out)


def test_same_seed_same_samples_different_seed_different():
    a = series(make_sensors(NOISY, 42), 'imu')
    np.testing.assert_array_equal(a, series(make_sensors(NOISY, 42), 'imu'))
    assert not np.allclose(a, series(make_sensors(NOISY, 43), 'imu'))


def test_adding_a_sensor_leaves_the_others_unchanged():
    alone = series(make_sensors({'imu': NOISY['imu']}, 5), 'imu')
    both = make_sensors(NOISY, 5)
    series(both, 'pressure')                       # interleaving does not matter either
    np.testing.assert_array_equal(alone, series(both, 'imu'))


def test_dropouts_at_the_configured_probability_without_changing_the_noise():
    n, p = 20000, 0.1
    s = one({'type': 'pressure', 'full_scale': 2e6, 'accuracy': 0.005, 'dropout': p}, seed=1)
    clean = one({'type': 'pressure', 'full_scale': 2e6, 'accuracy': 0.005}, seed=1)
    lost = 0
    for k in range(n):
        m, c = s.sample(truth(t=k * 0.1), ENV), clean.sample(truth(t=k * 0.1), ENV)
        if m is None:
            lost += 1
            assert s.status == 'dropout'
        else:
            assert m.pressure == c.pressure
    assert abs(lost / n - p) < 5 * math.sqrt(p * (1 - p) / n)


def test_fault_windows_dropout_and_freeze():
    s = one({'type': 'dvl', 'rate': 10, 'faults': [{'kind': 'freeze', 'start': 1.0, 'end': 2.0},
                                                   {'kind': 'dropout', 'start': 3.0, 'end': 4.0}]})
    got = {}
    for k in range(50):
        t = k * 0.1
        got[k] = s.sample(truth(t=t, position=(0, 0, 5), velocity=(0.01 * k, 0, 0)), ENV)
    held = got[9].velocity[0]
    for k in range(10, 20):
        assert got[k].t == pytest.approx(k * 0.1) and got[k].velocity[0] == held
    assert got[20].velocity[0] == pytest.approx(0.2)
    assert all(got[k] is None for k in range(30, 40))
    assert got[40] is not None


def test_due_follows_the_rate_on_a_finer_step():
    s = one({'type': 'pressure', 'full_scale': 2e6, 'rate': 10})
    ticks = [k for k in range(100) if s.due(k * 0.01)]
    assert ticks == list(range(0, 100, 10))


# ---- configuration errors ----------------------------------------------------------------------

@pytest.mark.parametrize('config, name', [
    ({'x': {'type': 'lidar'}}, 'sensors.x.type'),
    ({'x': {'type': 'imu', 'rate': -5}}, 'sensors.x.rate'),
    ({'x': {'type': 'imu', 'rate': 'fast'}}, 'sensors.x.rate'),
    ({'x': {'type': 'imu', 'dropout': 1.5}}, 'sensors.x.dropout'),
    ({'x': {'type': 'imu', 'gyro': {'sigma': -1}}}, 'sensors.x.gyro.sigma'),
    ({'x': {'type': 'imu', 'gyro': {'sigma': 1, 'density': 1}}}, 'sensors.x.gyro.density'),
    ({'x': {'type': 'imu', 'gyro': {'sigam': 1}}}, 'sensors.x.gyro.sigam'),
    ({'x': {'type': 'imu', 'position': [0, 1]}}, 'sensors.x.position'),
    ({'x': {'type': 'imu', 'attitude': {'source': 'pendulum'}}}, 'sensors.x.attitude.source'),
    ({'x': {'type': 'pressure'}}, 'sensors.x.full_scale'),
    ({'x': {'type': 'pressure', 'full_scale': 1e6, 'accuracy': 2}}, 'sensors.x.accuracy'),
    ({'x': {'type': 'dvl', 'min_altitude': 5, 'max_altitude': 2}}, 'sensors.x.max_altitude'),
    ({'x': {'type': 'range', 'kind': 'sideways'}}, 'sensors.x.kind'),
    ({'x': {'type': 'range', 'range': [1, 0]}}, 'sensors.x.range'),
    ({'x': {'type': 'gnss', 'origin': {'latitude_deg': 95}}}, 'sensors.x.origin.latitude_deg'),
    ({'x': {'type': 'imu', 'faults': [{'kind': 'melt', 'start': 1}]}}, 'sensors.x.faults[0].kind'),
    ({'x': {'type': 'imu', 'faults': [{'kind': 'freeze', 'start': 2, 'end': 1}]}},
     'sensors.x.faults[0].end'),
    ({'x': {'type': 'imu', 'dropuot': 0.1}}, 'sensors.x.dropuot'),
])
def test_invalid_configuration_names_the_key(config, name):
    with pytest.raises(ParameterError) as e:
        make_sensors(config, 0)
    assert e.value.name == name
    assert 'allowed' in str(e.value)


def test_invalid_seed_rejected():
    with pytest.raises(ParameterError):
        make_sensors({}, -1)


def test_unit_strings_are_converted():
    s = one({'type': 'pressure', 'full_scale': '300 psi', 'rate': 10})
    assert s.full_scale == pytest.approx(300 * PSI)
    assert s.topic == 'pressure' and s.frame_id == 'pressure_link' and s.period == 0.1


# ---- the ROV's parameter file against docs/rov.md#sensors ---------------------------------------

def test_rov_sensor_section_matches_the_seed():
    path = os.path.join(os.path.dirname(__file__), '..', 'ros_ws', 'src', 'vessel_sim', 'params',
                        'rov.yaml')
    s = make_sensors(load_vessel_config('rov', path=path)['sensors'], 0)
    assert {k: (v.topic, v.frame_id) for k, v in s.items()} == {
        'imu': ('imu/data', 'imu_link'), 'pressure': ('pressure', 'pressure_link'),
        'dvl': ('dvl', 'dvl_link'), 'range': ('range', 'sonar_link')}
    assert s['dvl'].altitude_topic == 'altitude'
    assert (s['dvl'].min_altitude, s['dvl'].max_altitude) == (1.0, 200.0)
    assert s['pressure'].noise.sigma == pytest.approx(0.005 * 300 * PSI / 2)
    assert s['imu'].attitude.high == pytest.approx(15 * DEG)
    assert s['imu'].max_tilt == pytest.approx(20 * DEG)
    assert s['range'].max_range == 50.0
    imu = s['imu']
    assert imu.sample(truth(euler=(16 * DEG, 14 * DEG, 0)), ENV).orientation_variance[0] == -1
