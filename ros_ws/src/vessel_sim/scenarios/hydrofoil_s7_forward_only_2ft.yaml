# Source: Nagara (1974) thesis, docs/hydrofoil.md#scenarios (36 kt, calm water,
# K1 = 5 deg/ft, K2 = -98 deg/rad, K3 = -82 deg/rad, flaps +-5 deg, 0.025 s RK4).
# Single-foil design of chapter IV: the +2.0 ft command is flown from 9.5 to 11.5 ft (the thesis's
# start height is not legible; fixed incidences give equilibrium at any height) [I].
description: "S7 (thesis Fig. 15): forward foil only (aft flaps fixed), height command +2 ft, 5 deg/ft (30 s)"
vessel: hydrofoil
duration: 30.0
mode: lockstep
seed: 1
dt: 0.025                 # the thesis's RK4 step (DELT)
control_rate: 40.0        # controller period = the integration step
state_rate: 40.0
initial: {down: -2.8956}
nodes:
  - {package: vessel_control, executable: foil_height, parameters: {mode: forward_only}}
setpoints:
  - t: 0.0
    topic: setpoint/height_pitch_roll
    type: vessel_msgs/msg/HeightPitchRollSetpoint
    fields: {height: 3.5052, pitch: 0.0, roll: 0.0}
metrics: vessel_sim.metrics.hydrofoil:height_step
plots: vessel_sim.plots.hydrofoil:response
