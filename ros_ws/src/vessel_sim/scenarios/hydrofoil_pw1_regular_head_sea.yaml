# Proposed extension [P] of the thesis runs (docs/hydrofoil.md#scenarios; no thesis result to
# compare with).
description: "P-W1: regular head sea H = 2 ft, lambda = 150 ft at 36 kt and 11.5 ft, nagara1974 law (60 s)"
vessel: hydrofoil
duration: 60.0
mode: lockstep
seed: 1
dt: 0.025                 # the thesis's RK4 step (DELT)
control_rate: 40.0        # controller period = the integration step
state_rate: 40.0
initial: {down: -3.5052}
environment:
  # Airy head sea H = 2 ft, lambda = 150 ft (omega = 1.161 rad/s, encounter 3.675 rad/s at 60 ft/s),
  # zero phase at the CG at t = 0; `direction` is where the waves come from (north = ahead)
  waves: {type: regular, height: 0.6096, wavelength: 45.72, direction: 0.0, phase: 0.0}
nodes:
  - {package: vessel_control, executable: foil_height, parameters: {mode: nagara1974}}
setpoints:
  - t: 0.0
    topic: setpoint/height_pitch_roll
    type: vessel_msgs/msg/HeightPitchRollSetpoint
    fields: {height: 3.5052, pitch: 0.0, roll: 0.0}
metrics: vessel_sim.metrics.hydrofoil:seaway
plots: vessel_sim.plots.hydrofoil:seaway
