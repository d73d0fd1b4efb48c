"""GNSS receiver: latitude/longitude from the NED position. No ROS imports.

Keys: origin: {latitude_deg, longitude_deg, altitude} (plain degrees, not unit strings: the
geographic point of NED (0, 0, 0)); horizontal: {...} noise keys for north/east [m];
vertical: {...} noise keys for down [m]; plus the common keys.

Mapping: the emulator's flat north/east are read as distances along the WGS-84 ellipsoid, north
along the meridian through the origin, east along the parallel of the vessel's latitude (the
ellipsoidal sinusoidal projection centred on the origin's meridian). Latitude inverts the
meridian arc length (Snyder 1987 eq. 3-21, sub-millimetre) by Newton iteration; longitude =
east / (N(lat) cos lat). Both legs are exact to well under 1 cm over 50 km; altitude is the
origin's altitude minus down.
"""
import math

import numpy as np

from .base import Sensor, sensor_point
from .measurements import FixMeasurement

A = 6378137.0                    # WGS-84 semi-major axis [m]
F = 1.0 / 298.257223563          # WGS-84 flattening
E2 = F * (2.0 - F)
_M0 = 1.0 - E2 / 4.0 - 3.0 * E2 ** 2 / 64.0 - 5.0 * E2 ** 3 / 256.0
_M2 = 3.0 * E2 / 8.0 + 3.0 * E2 ** 2 / 32.0 + 45.0 * E2 ** 3 / 1024.0
_M4 = 15.0 * E2 ** 2 / 256.0 + 45.0 * E2 ** 3 / 1024.0
_M6 = 35.0 * E2 ** 3 / 3072.0


def meridian_arc(lat):
    """Distance along the meridian from the equator to latitude `lat` [rad], metres."""
    return A * (_M0 * lat - _M2 * math.sin(2 * lat) + _M4 * math.sin(4 * lat)
                - _M6 * math.sin(6 * lat))


def meridian_radius(lat):
    s = math.sin(lat)
    return A * (1.0 - E2) / (1.0 - E2 * s * s) ** 1.5


def normal_radius(lat):
    s = math.sin(lat)
    return A / math.sqrt(1.0 - E2 * s * s)


def ned_to_geodetic(north, east, down, lat0, lon0, alt0):
    """(latitude, longitude) [rad] and altitude [m] of a NED point, origin (lat0, lon0, alt0)."""
    target = meridian_arc(lat0) + north
    lat = lat0 + north / meridian_radius(lat0)
    for _ in range(3):
        lat += (target - meridian_arc(lat)) / meridian_radius(lat)
    lon = lon0 + east / (normal_radius(lat) * math.cos(lat))
    return lat, lon, float(alt0 - down)


class Gnss(Sensor):
    type = 'gnss'
    default_topic = 'gnss/fix'
    default_frame = 'gnss_link'
    default_rate = 1.0

    def _configure(self, p):
        origin = self.section(p, 'origin')
        self.lat0 = math.radians(origin.number('latitude_deg', 0.0, low=-89.0, high=89.0))
        self.lon0 = math.radians(origin.number('longitude_deg', 0.0, low=-180.0, high=180.0))
        self.alt0 = origin.number('altitude', 0.0)
        self.horizontal = self.channel(self.section(p, 'horizontal'), 2)
        self.vertical = self.channel(self.section(p, 'vertical'), 1)
        h, v = self.horizontal.variance[0], self.vertical.variance[0]
        self.variance_enu = np.array([h, h, v])
        self.variance_enu.setflags(write=False)

    def _measure(self, truth, env, dt):
        point = sensor_point(truth, self.position)[0]   # antenna position, NED
        ne = self.horizontal.apply(point[0:2], dt)
        down = self.vertical.apply(point[2:3], dt)[0]
        lat, lon, alt = ned_to_geodetic(ne[0], ne[1], down, self.lat0, self.lon0, self.alt0)
        return FixMeasurement(t=truth.t, latitude=math.degrees(lat),
                              longitude=math.degrees(((lon + math.pi) % (2 * math.pi)) - math.pi),
                              altitude=alt, variance_enu=self.variance_enu)
