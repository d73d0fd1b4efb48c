"""What each emulated sensor outputs: plain dataclasses in the marine convention (NED/FRD, SI).

The plant node converts these to standard ROS messages (ENU/FLU) in one place
(`vessel_sim.nodes.ros_convert`). A sensor returns None for a sample lost to a dropout.
Variances are of the published value (white noise plus quantisation), per axis; a variance of
-1 marks a quantity the sensor does not provide at this sample (REP-145 / sensor_msgs convention).
"""
from dataclasses import dataclass

import numpy as np


@dataclass
class ImuMeasurement:
    t: float
    orientation: np.ndarray          # roll, pitch, heading [rad]
    #                                  (inclinometer + compass / vertical gyro)
    orientation_variance: np.ndarray  # per angle [rad^2]; -1 in element 0 when unavailable
    angular_velocity: np.ndarray     # body FRD [rad/s]
    angular_velocity_variance: np.ndarray
    linear_acceleration: np.ndarray  # body FRD specific force [m/s^2] (level at rest: (0, 0, -g))
    linear_acceleration_variance: np.ndarray


@dataclass
class PressureMeasurement:
    t: float
    pressure: float                  # absolute [Pa]
    variance: float                  # [Pa^2]


@dataclass
class VelocityMeasurement:           # DVL bottom/water track, Doppler or speed log
    t: float
    velocity: np.ndarray             # body FRD [m/s] (bottom track: over ground;
    #                                  water track: through water)
    variance: np.ndarray             # per axis [m^2/s^2]
    bottom_lock: bool                # False: velocity not valid (not published)
    altitude: float                  # DVL altitude above the seabed [m], inf when unknown


@dataclass
class RangeMeasurement:              # altitude, forward range sonar, hydrofoil height sensor
    t: float
    range: float                     # [m]; +inf nothing within max range,
    #                                  -inf closer than min range
    variance: float                  # [m^2]
    min_range: float
    max_range: float
    field_of_view: float             # [rad]
    radiation_type: int              # sensor_msgs/Range: 0 ultrasound, 1 infrared


@dataclass
class FixMeasurement:                # GNSS position
    t: float
    latitude: float                  # [deg]
    longitude: float                 # [deg]
    altitude: float                  # [m] above the reference ellipsoid (sea level here)
    variance_enu: np.ndarray         # east, north, up [m^2]


@dataclass
class WindMeasurement:               # anemometer: apparent wind relative to the vessel
    t: float
    speed: float                     # [m/s]
    angle: float                     # direction the wind comes FROM, relative to the bow,
    #                                  clockwise [rad]
    velocity_body: np.ndarray        # apparent air velocity (where the air goes) in body FRD [m/s]
    variance: float                  # speed variance [m^2/s^2]
