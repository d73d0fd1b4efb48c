# Automatic trim controller status on `trim/status` (submarine).
std_msgs/Header header

uint8 MODE_IN_TRIM = 0
uint8 MODE_HEAVY = 1          # pump auxiliary -> sea
uint8 MODE_LIGHT = 2          # flood sea -> auxiliary
uint8 MODE_HEAVY_FORWARD = 3  # forward trim -> after trim
uint8 MODE_LIGHT_FORWARD = 4  # after trim -> forward trim
uint8 MODE_DISENGAGED = 5     # e.g. in a turn

uint8 mode
bool acting                   # false: advise only (operator consent not given)
uint8 pump_lineup             # BallastCommand line-up ordered (or advised)
float64 heave_velocity_error  # e_w = w_model - w_plant [m/s]
float64 pitch_rate_error      # e_q = q_model - q_plant [rad/s]
float64 ordered_weight        # ordered heavy (+) / light (-) bias [kg]
