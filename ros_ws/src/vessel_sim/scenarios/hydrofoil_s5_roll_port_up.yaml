# Source: Nagara (1974) thesis, docs/hydrofoil.md#scenarios (36 kt, calm water,
# K1 = 5 deg/ft, K2 = -98 deg/rad, K3 = -82 deg/rad, flaps +-5 deg, 0.025 s RK4).
description: "S5 (thesis Fig. 29): roll recovery from 2 deg port up (starboard down) at 11.5 ft, nagara1974 law (10 s)"
vessel: hydrofoil
duration: 10.0
mode: lockstep
seed: 1
dt: 0.025                 # the thesis's RK4 step (DELT)
control_rate: 40.0        # controller period = the integration step
state_rate: 40.0
initial: {down: -3.5052, roll: 0.0349066}    # +2 deg = starboard down, port up
nodes:
  - {package: vessel_control, executable: foil_height, parameters: {mode: nagara1974}}
setpoints:
  - t: 0.0
    topic: setpoint/height_pitch_roll
    type: vessel_msgs/msg/HeightPitchRollSetpoint
    fields: {height: 3.5052, pitch: 0.0, roll: 0.0}
metrics: vessel_sim.metrics.hydrofoil:roll_recovery
plots: vessel_sim.plots.hydrofoil:response
