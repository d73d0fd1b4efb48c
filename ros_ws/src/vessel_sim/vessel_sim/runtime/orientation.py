"""The orientation of a law's IMU input (sensor_msgs/Imu, base_link in ENU), the last valid one
held: the one way every law reads an IMU's orientation (`Law.subscribe_imu`). No rclpy.

A sample's orientation is invalid when its quaternion is not finite or not of unit length, or
when the sensor marks it as not provided (orientation_covariance[0] = -1, REP-145: a compass
tilted beyond its range). An invalid one is reported on /diagnostics ('orientation invalid',
with how it is invalid) and not used: the law keeps the last valid orientation.
"""
import math

from .. import frames

UNIT_TOLERANCE = 1e-3       # |norm - 1| of a quaternion taken as a rotation


def quaternion_problem(x, y, z, w):
    """Why (x, y, z, w) is not a rotation, or None."""
    if not all(math.isfinite(v) for v in (x, y, z, w)):
        return f'non-finite quaternion {[x, y, z, w]}'
    if abs(math.sqrt(x * x + y * y + z * z + w * w) - 1.0) > UNIT_TOLERANCE:
        return 'not a unit quaternion'
    return None


class Orientation:
    """`euler`: the last valid (roll, pitch, heading) [rad, NED/FRD, heading in [0, 2 pi)], None
    before the first; `fresh`: whether the latest sample's orientation was valid."""

    CONDITION = 'orientation invalid'

    def __init__(self, law, topic):
        self.law, self.topic = law, topic
        self.euler = None
        self.fresh = False

    def read(self, msg):
        """Take the orientation of an Imu message; returns `euler`."""
        o = msg.orientation
        problem = 'not provided (covariance -1)' if msg.orientation_covariance[0] < 0.0 \
            else quaternion_problem(o.x, o.y, o.z, o.w)
        self.fresh = problem is None
        if problem is None:
            self.euler = frames.marine_from_enu_quaternion([o.x, o.y, o.z, o.w])
            self.law.diag.clear(self.CONDITION)
        else:
            held = 'last valid one held' if self.euler is not None else 'none valid yet'
            self.law.report(self.CONDITION, f'{self.topic} orientation {problem}: {held}')
        return self.euler
