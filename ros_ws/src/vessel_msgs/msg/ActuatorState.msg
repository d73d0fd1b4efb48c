# Where every actuator really is, after limits, dead bands and dynamics (published on `actuators`).
# Arrays are empty when the vessel has no such actuator.
std_msgs/Header header

ControlSurfaces surfaces          # actual surface angles [rad] (header unused)
FoilFlaps flaps                   # actual flap angles [rad] (header unused)

string[] thruster_names
float64[] thruster_thrust         # produced thrust [N]
float64[] thruster_shaft_speed    # [rad/s]
bool[] thruster_saturated         # demand beyond the thrust limit

float64 shaft_speed               # main propeller shaft [rad/s]
float64 engine_order              # actual engine order / steam fraction [-1, 1]
float64 propeller_thrust          # [N]

string[] tank_names
float64[] tank_water_mass         # variable ballast water in each tank [kg] (negative allowed)
uint8 pump_lineup                 # BallastCommand line-up in use
float64 pump_flow                 # [kg/s]
