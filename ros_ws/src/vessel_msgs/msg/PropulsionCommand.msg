# Main propulsion command on `cmd/propulsion`. `mode` says which field is used.
std_msgs/Header header

uint8 SHAFT_SPEED = 0     # follow shaft_speed
uint8 ENGINE_ORDER = 1    # follow engine_order (telegraph/steam fraction)
uint8 SPEED = 2           # hold a commanded speed through the water (submarine u_c)

uint8 mode
float64 shaft_speed       # [rad/s], positive ahead
float64 engine_order      # [-1, 1], fraction of full ahead (negative astern)
float64 speed             # [m/s] commanded speed through the water
