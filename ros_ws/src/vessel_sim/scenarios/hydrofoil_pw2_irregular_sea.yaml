# Proposed extension [P] of the thesis runs (docs/hydrofoil.md#scenarios; no thesis result to
# compare with).
description: "P-W2: irregular head sea ITTC Hs = 4 ft, Tp = 5.5 s at 36 kt and 11.5 ft, nagara1974 law (120 s; --set nodes.0.parameters.mode=platform for the ride-control law)"
vessel: hydrofoil
duration: 120.0
mode: lockstep
seed: 1
dt: 0.025                 # the thesis's RK4 step (DELT)
control_rate: 40.0        # controller period = the integration step
state_rate: 40.0
initial: {down: -3.5052}
environment:
  # ITTC (Bretschneider) head sea Hs = 4 ft, Tp = 5.5 s (upper sea state 3): 200 components over
  # 0.3-3.0 rad/s, phases from the scenario seed
  waves: {type: irregular, spectrum: ittc, significant_height: 1.2192, peak_period: 5.5,
          components: 200, omega_min: 0.3, omega_max: 3.0, direction: 0.0}
nodes:
  - {package: vessel_control, executable: foil_height, parameters: {mode: nagara1974}}
setpoints:
  - t: 0.0
    topic: setpoint/height_pitch_roll
    type: vessel_msgs/msg/HeightPitchRollSetpoint
    fields: {height: 3.5052, pitch: 0.0, roll: 0.0}
metrics: vessel_sim.metrics.hydrofoil:seaway
plots: vessel_sim.plots.hydrofoil:seaway
