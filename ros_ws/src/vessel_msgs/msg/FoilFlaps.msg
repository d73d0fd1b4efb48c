# Hydrofoil flap angles [rad] on `cmd/foils`, and inside ActuatorState as reached.
# Positive = trailing edge down = more lift on that panel. Limited to +-5 deg by the plant.
std_msgs/Header header

float64 forward          # forward (centre) foil flap, "elevator", delta_F
float64 aft_mid          # aft foil mid-section flap, delta_A
float64 aft_port         # aft port outboard flap ("aileron"), delta_P
float64 aft_starboard    # aft starboard outboard flap ("aileron"), delta_S
