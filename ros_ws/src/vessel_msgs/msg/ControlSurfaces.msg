# Control surface angles [rad]: a command on `cmd/control_surfaces`, and inside ActuatorState the
# positions reached after rate/position limits and lags.
# Sign convention at the ROS interface (the same for every vessel; models convert internally):
#   rudder            positive turns the bow to starboard (heading increases)
#   stern_planes      positive = trailing edge down: upward force at the stern, bow-down moment (dive)
#   fairwater_planes  positive = trailing edge down: upward force forward, bow-up moment (rise);
#                     sail planes on the submarine (bow planes on other boats)
# Fields a vessel does not have are ignored by its plant.
std_msgs/Header header

float64 rudder
float64 stern_planes
float64 fairwater_planes
