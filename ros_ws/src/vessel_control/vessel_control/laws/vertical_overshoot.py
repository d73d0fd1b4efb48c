"""NSRDC vertical-plane overshoot manoeuvre (Drurey 1975 L567-581, scenario S1). No ROS.

Stern planes to +angle (dive) at the start; when the pitch reaches the check angle (bow down) they
are reversed to -angle and held ('overshoot'); in the 'zigzag' variant they are reversed again
each time the pitch passes the check angle the other way (not stated in the thesis).
Fairwater planes and rudder stay at zero.
"""
import math

from vessel_sim.parameters import ParameterError

VARIANTS = ('overshoot', 'zigzag')


class VerticalOvershoot:
    def __init__(self, plane_angle=math.radians(20.0), check_pitch=math.radians(5.0),
                 variant='overshoot', execute_time=0.0):
        if not (math.isfinite(plane_angle) and 0.0 < plane_angle <= math.radians(45.0)):
            raise ParameterError('overshoot_plane_angle', plane_angle, '(0, 45 deg]')
        if not (math.isfinite(check_pitch) and 0.0 < check_pitch <= math.radians(30.0)):
            raise ParameterError('overshoot_check_pitch', check_pitch, '(0, 30 deg]')
        if variant not in VARIANTS:
            raise ParameterError('overshoot_variant', variant, 'one of ' + ', '.join(VARIANTS))
        self.angle, self.check, self.variant = plane_angle, check_pitch, variant
        self.execute_time = execute_time
        self.order = 0.0
        self.reversals = 0

    def update(self, t, pitch):
        """Stern plane order [rad] (ControlSurfaces convention: + = dive)."""
        if t < self.execute_time:
            return 0.0
        if self.order == 0.0:
            self.order = self.angle
        if self.order > 0.0 and pitch <= -self.check and \
                (self.reversals == 0 or self.variant == 'zigzag'):
            self.order, self.reversals = -self.angle, self.reversals + 1
        elif self.order < 0.0 and pitch >= self.check and self.variant == 'zigzag':
            self.order, self.reversals = self.angle, self.reversals + 1
        return self.order
