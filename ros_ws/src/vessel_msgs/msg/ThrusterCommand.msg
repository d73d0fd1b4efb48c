# Thrust demand per thruster [N] on `cmd/thrusters`, in the order of the vessel's thruster
# configuration (ROV: F1 port horizontal, F2 starboard horizontal, F3 port inclined, F4 starboard
# inclined). Positive = thrust along the thruster's positive axis (see README). The plant applies
# limits, the dead band and the shaft dynamics.
std_msgs/Header header

float64[] thrust
