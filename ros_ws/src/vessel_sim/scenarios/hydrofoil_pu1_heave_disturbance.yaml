# Proposed extension [P] of the thesis runs (docs/hydrofoil.md#scenarios; no thesis result to
# compare with).
description: "P-U1: heave-rate disturbance w(0) = 1 ft/s at 11.5 ft, 36 kt, nagara1974 law (10 s)"
vessel: hydrofoil
duration: 10.0
mode: lockstep
seed: 1
dt: 0.025                 # the thesis's RK4 step (DELT)
control_rate: 40.0        # controller period = the integration step
state_rate: 40.0
initial: {down: -3.5052, w: 0.3048}   # 1 ft/s downwards
nodes:
  - {package: vessel_control, executable: foil_height, parameters: {mode: nagara1974}}
setpoints:
  - t: 0.0
    topic: setpoint/height_pitch_roll
    type: vessel_msgs/msg/HeightPitchRollSetpoint
    fields: {height: 3.5052, pitch: 0.0, roll: 0.0}
metrics: vessel_sim.metrics.hydrofoil:heave_disturbance
plots: vessel_sim.plots.hydrofoil:response
