# Proposed extension [P] of the thesis runs (docs/hydrofoil.md#scenarios; no thesis result to
# compare with).
description: "P-T1: roll command +2 deg at t = 1 s, no heading control, 36 kt, 11.5 ft (30 s): roll, sideslip, yaw rate, heading"
vessel: hydrofoil
duration: 30.0
mode: lockstep
seed: 1
dt: 0.025                 # the thesis's RK4 step (DELT)
control_rate: 40.0        # controller period = the integration step
state_rate: 40.0
initial: {down: -3.5052}
nodes:
  - {package: vessel_control, executable: foil_height, parameters: {mode: nagara1974}}
setpoints:
  - t: 0.0
    topic: setpoint/height_pitch_roll
    type: vessel_msgs/msg/HeightPitchRollSetpoint
    fields: {height: 3.5052, pitch: 0.0, roll: 0.0}
  - t: 1.0                  # +2 deg, starboard down
    topic: setpoint/height_pitch_roll
    type: vessel_msgs/msg/HeightPitchRollSetpoint
    fields: {height: 3.5052, pitch: 0.0, roll: 0.0349066}
metrics: vessel_sim.metrics.hydrofoil:roll_command
plots: vessel_sim.plots.hydrofoil:response
