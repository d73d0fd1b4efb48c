# Hydrofoil foil-height controller setpoint on `setpoint/height_pitch_roll`.
std_msgs/Header header

float64 height   # [m] height of the CG above the calm water surface (thesis: 11.5 ft)
float64 pitch    # [rad], bow up positive
float64 roll     # [rad], starboard down positive
