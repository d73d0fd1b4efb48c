# Container ship (TNO "Abel Tasman"), docs/ship.md#manoeuvres.
description: Turning circle, 35 deg port at 22 kn, calm (ITTC advance, transfer, tactical and steady diameter;
  IMO check)
vessel: ship
duration: 2050.0
mode: lockstep
seed: 1
control_rate: 2.0
state_rate: 10.0
initial: {u: 11.3178, heading: 0.0}
nodes:
- package: vessel_sim
  executable: manoeuvre
  parameters: {manoeuvre: turning, rudder_angle: 35.0, side: port, execute_time: 10.0, rate: 2.0}
metrics: vessel_sim.metrics.ship:turning
plots: vessel_sim.plots.ship:manoeuvre
