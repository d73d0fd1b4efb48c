# Ground-truth vessel state in the marine convention of the source studies:
# NED earth frame (origin at the scenario's start point), FRD body frame (x forward, y starboard,
# z down), ZYX Euler angles. SI units. Standard ROS consumers should use nav_msgs/Odometry on `odom`
# (ENU/FLU); this message is for marine users and plots.
std_msgs/Header header

string vessel                  # model name: rov, submarine, ship, hydrofoil

# Position of the body origin (CG unless the model says otherwise) in NED [m]
float64 north
float64 east
float64 down                   # positive below the undisturbed water surface

# Euler angles ZYX [rad]
float64 roll                   # phi, starboard down positive
float64 pitch                  # theta, bow up positive
float64 heading                # psi, clockwise from north, wrapped to [0, 2 pi)

# Body-frame (FRD) linear velocity relative to the earth [m/s]
float64 surge                  # u
float64 sway                   # v
float64 heave                  # w, positive down

# Body-frame (FRD) angular velocity [rad/s]
float64 roll_rate              # p
float64 pitch_rate             # q
float64 yaw_rate               # r

float64 speed_over_ground      # |horizontal earth velocity| [m/s]
float64 speed_through_water    # |body velocity relative to the water| [m/s]
float64 course_over_ground     # [rad], clockwise from north, [0, 2 pi)
float64 drift_angle            # beta = atan2(v_r, u_r), body velocity relative to the water [rad]
float64 depth                  # depth of the body origin below the surface [m] (= down)
