# Heading autopilot setpoint on `setpoint/heading`.
std_msgs/Header header

float64 heading        # [rad], clockwise from north
float64 max_turn_rate  # [rad/s] for course changes, 0 = autopilot default
