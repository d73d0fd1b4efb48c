"""The test boat's own law (law.heading_hold in its dist-info: a plugin package brings laws as it
brings vessels): a constant surge force and a PD on the heading of `setpoint/heading`, from the
IMU, as a wrench on `cmd/wrench` for the thrust allocator. Before the first setpoint it holds the
heading of its first tick."""
import math

from geometry_msgs.msg import WrenchStamped
from vessel_msgs.msg import HeadingSetpoint

from vessel_sim import frames
from vessel_sim.runtime.law import Law


class HeadingHold(Law):
    node_name = 'heading_hold'

    def __init__(self, params, context):
        super().__init__(params, context)
        self.surge = params.number('surge_force', 80.0, low=-500.0, high=500.0)      # [N]
        self.kp = params.number('kp', 40.0, low=0.0)       # [N m / rad]
        self.kd = params.number('kd', 30.0, low=0.0)       # [N m / (rad/s)]
        self.yaw_rate, self.hold = 0.0, None
        self.setpoints = self.schedule('setpoint/heading', HeadingSetpoint)
        self.orientation = self.subscribe_imu('imu/data', self._on_imu)
        self.publish('cmd/wrench', WrenchStamped)

    def _on_imu(self, msg):
        w = msg.angular_velocity
        self.yaw_rate = float(frames.flu_to_frd([w.x, w.y, w.z])[2])

    def compute(self, t_ns):
        heading = self.orientation.euler[2]
        sp = self.setpoints.current(t_ns)
        if self.hold is None:
            self.hold = heading
        target = sp.heading if sp is not None else self.hold
        error = (target - heading + math.pi) % (2.0 * math.pi) - math.pi
        yaw_moment = self.kp * error - self.kd * self.yaw_rate       # FRD: bow to starboard
        msg = WrenchStamped()
        msg.header.frame_id = self.frame('base_link')
        msg.wrench.force.x = self.surge
        msg.wrench.torque.z = -yaw_moment                            # FLU
        return [('cmd/wrench', msg)]
