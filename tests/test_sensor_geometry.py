"""Sensor geometry: range sonar to walls, altimeter, hydrofoil height over waves, GNSS,
anemometer."""
import math

import numpy as np
import pytest
from scipy.integrate import quad

from vessel_sim.environment.world import Environment
from vessel_sim.sensors.factory import make_sensors
from vessel_sim.sensors.gnss import A, E2

from sensor_truth import DEG, truth


def one(config, seed=0):
    return make_sensors({'s': config}, seed)['s']


WALL = Environment({'seabed_depth': 15.0, 'walls': [{'north': 20.0, 'east': 0.0,
                                                      'normal_heading': math.pi}]})
SONAR = {'type': 'range', 'kind': 'forward', 'min_range': 0.3, 'max_range': 50.0,
         'position': [0.5, 0.0, 0.0]}


def test_forward_range_to_a_wall():
    s = one(SONAR)
    assert s.topic == 'range' and s.frame_id == 'sonar_link'
    assert s.sample(truth(), WALL).range == pytest.approx(19.5)
    psi = 30 * DEG
    m = s.sample(truth(euler=(0, 0, psi)), WALL)
    assert m.range == pytest.approx((20.0 - 0.5 * math.cos(psi)) / math.cos(psi))


def test_forward_range_out_of_limits_reads_inf():
    s = one(SONAR)
    assert s.sample(truth(position=(-40.0, 0, 5)), WALL).range == math.inf    # 60 m > max
    assert s.sample(truth(euler=(0, 0, math.pi)), WALL).range == math.inf      # facing away
    assert s.sample(truth(position=(19.3, 0, 5)), WALL).range == -math.inf     # 0.2 m < min


def test_range_noise_and_quantisation():
    s = one(dict(SONAR, sigma=0.05, quantum=0.01), seed=2)
    r = np.array([s.sample(truth(t=0.1 * k), WALL).range for k in range(5000)])
    assert abs(r.mean() - 19.5) < 4 * 0.05 / math.sqrt(5000)
    assert abs(r.std() / 0.05 - 1) < 0.05
    np.testing.assert_allclose(r / 0.01, np.round(r / 0.01), atol=1e-6)
    assert s.sample(truth(), WALL).variance == pytest.approx(0.05 ** 2 + 0.01 ** 2 / 12)


def test_altimeter_along_body_z():
    s = one({'type': 'range', 'kind': 'altitude', 'position': [0, 0, 0.25], 'max_range': 100})
    assert s.topic == 'altitude'
    assert s.sample(truth(), WALL).range == pytest.approx(9.75)
    m = s.sample(truth(euler=(0, 20 * DEG, 0)), WALL)
    assert m.range == pytest.approx((10.0 - 0.25 * math.cos(20 * DEG)) / math.cos(20 * DEG))


class Swell:
    """Stand-in wave field: eta = a cos(k north - w t), positive up."""
    a, k, w = 0.3, 0.04189 / 0.3048, 1.161

    def elevation(self, t, north, east):
        return self.a * math.cos(self.k * north - self.w * t)


def test_height_sensor_follows_the_local_wave_elevation():
    env = Environment({})
    env.waves = Swell()
    arm = 68 * 0.3048                      # the hydrofoil's sensor, 68 ft forward of the CG
    s = one({'type': 'range', 'kind': 'height', 'position': [arm, 0.0, -1.0], 'max_range': 30})
    assert s.topic == 'height' and s.frame_id == 'height_sensor_link'
    for t in np.linspace(0.0, 6.0, 13):
        north = 12.0 * t
        m = s.sample(truth(t=t, position=(north, 0.0, -3.5)), env)
        assert m.range == pytest.approx(3.5 + 1.0 - Swell().elevation(t, north + arm, 0.0))
    calm = one({'type': 'range', 'kind': 'height', 'position': [arm, 0.0, 0.0]})
    pitch = 2 * DEG   # bow up raises the bow sensor: listing h = -Z_E + LXH sin(theta)
    m = calm.sample(truth(position=(0, 0, -3.5), euler=(0, pitch, 0)), Environment({}))
    assert m.range == pytest.approx(3.5 + arm * math.sin(pitch))


# ---- GNSS ----------------------------------------------------------------------------------

def gnss(lat, lon=10.0):
    return one({'type': 'gnss', 'origin': {'latitude_deg': lat, 'longitude_deg': lon}})


def test_gnss_origin_maps_to_itself():
    m = gnss(48.0, -4.5).sample(truth(position=(0, 0, 0)), Environment({}))
    assert (m.latitude, m.longitude, m.altitude) == pytest.approx((48.0, -4.5, 0.0), abs=1e-12)


def test_gnss_one_km_north():
    # 0.008993 deg/km is the mean-radius sphere (R = 6371 km) figure; on WGS-84 it holds near
    # 48 N; at the equator the meridian radius a(1 - e^2) gives 0.0090437 deg/km.
    m = gnss(48.0).sample(truth(position=(1000.0, 0, 0)), Environment({}))
    assert m.latitude - 48.0 == pytest.approx(0.008993, abs=1e-6)
    m = gnss(0.0).sample(truth(position=(1000.0, 0, 0)), Environment({}))
    assert m.latitude == pytest.approx(1000.0 / (A * (1 - E2)) * 180 / math.pi, rel=1e-6)


@pytest.mark.parametrize('lat0', [0.0, 45.0, 60.0])
def test_gnss_north_within_a_centimetre_over_50_km(lat0):
    # reference: numerical integration of the meridian radius of curvature
    sensor = gnss(lat0)
    m = sensor.sample(truth(position=(50e3, 0, 0)), Environment({}))
    arc, _ = quad(lambda p: A * (1 - E2) / (1 - E2 * math.sin(p) ** 2) ** 1.5,
                  math.radians(lat0), math.radians(m.latitude), epsabs=1e-6)
    assert abs(arc - 50e3) < 0.01


def test_gnss_east_along_the_parallel():
    # WGS-84 length of a degree of longitude at 60 N: 55.800 km (standard table)
    m = gnss(60.0, 0.0).sample(truth(position=(0, 55800.0, 0)), Environment({}))
    assert m.longitude == pytest.approx(1.0, abs=2e-5)


def test_gnss_noise_and_variance():
    s = one({'type': 'gnss', 'horizontal': {'sigma': 2.0}, 'vertical': {'sigma': 4.0}}, seed=9)
    lat = np.array([s.sample(truth(t=k, position=(0, 0, 0)), Environment({})).latitude
                    for k in range(5000)])
    north = np.radians(lat) * A * (1 - E2)
    assert abs(north.std() / 2.0 - 1) < 0.05
    np.testing.assert_allclose(s.sample(truth(), Environment({})).variance_enu, [4, 4, 16])


# ---- anemometer -------------------------------------------------------------------------------

def test_apparent_wind_head_and_beam():
    env = Environment({'wind': {'speed': 10.0, 'direction': 0.0}})       # from the north
    s = one({'type': 'anemometer'})
    m = s.sample(truth(velocity=(5.0, 0, 0)), env)                        # heading north
    assert m.speed == pytest.approx(15.0) and m.angle == pytest.approx(0.0)
    m = s.sample(truth(velocity=(5.0, 0, 0), euler=(0, 0, -math.pi / 2)), env)   # heading west
    assert m.speed == pytest.approx(math.hypot(10.0, 5.0))
    assert m.angle == pytest.approx(math.atan2(10.0, 5.0))                # from starboard bow
    np.testing.assert_allclose(m.velocity_body, [-5.0, -10.0, 0.0], atol=1e-12)


def test_anemometer_noise():
    env = Environment({'wind': {'speed': 10.0, 'direction': 0.0}})
    s = one({'type': 'anemometer', 'speed': {'sigma': 0.5}, 'angle': {'sigma': 0.05}}, seed=4)
    ms = [s.sample(truth(t=k), env) for k in range(5000)]
    speed = np.array([m.speed for m in ms])
    assert abs(speed.mean() - 10.0) < 4 * 0.5 / math.sqrt(5000)
    assert abs(speed.std() / 0.5 - 1) < 0.05 and ms[0].variance == pytest.approx(0.25)
