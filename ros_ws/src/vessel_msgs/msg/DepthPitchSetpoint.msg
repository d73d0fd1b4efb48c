# Depth/pitch autopilot setpoint on `setpoint/depth_pitch`.
std_msgs/Header header

float64 depth     # [m], positive down
float64 pitch     # [rad], bow up positive
float64 speed     # [m/s] commanded speed through the water (NaN: keep current)
