# Source: Nagara (1974) thesis, docs/hydrofoil.md#scenarios (36 kt, calm water,
# K1 = 5 deg/ft, K2 = -98 deg/rad, K3 = -82 deg/rad, flaps +-5 deg, 0.025 s RK4).
# Single-foil design of chapter IV: the +0.5 ft command is flown from 11.0 to 11.5 ft (the thesis's
# start height is not legible; fixed incidences give equilibrium at any height) [I].
description: "S9 (thesis Fig. 18): aft foil only, height command +0.5 ft, -47 deg/ft (30 s)"
vessel: hydrofoil
duration: 30.0
mode: lockstep
seed: 1
dt: 0.025                 # the thesis's RK4 step (DELT)
control_rate: 40.0        # controller period = the integration step
state_rate: 40.0
initial: {down: -3.3528}    # 11.0 ft
nodes:
  - {package: vessel_control, executable: foil_height, parameters: {mode: aft_only}}
setpoints:
  - t: 0.0
    topic: setpoint/height_pitch_roll
    type: vessel_msgs/msg/HeightPitchRollSetpoint
    fields: {height: 3.5052, pitch: 0.0, roll: 0.0}
metrics: vessel_sim.metrics.hydrofoil:height_step
plots: vessel_sim.plots.hydrofoil:response
