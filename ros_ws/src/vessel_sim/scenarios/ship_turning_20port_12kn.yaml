# Container ship (TNO "Abel Tasman"), docs/ship.md#manoeuvres.
description: Turning circle, 20 deg port at 12 kn, calm
vessel: ship
duration: 1600.0
mode: lockstep
seed: 1
control_rate: 2.0
state_rate: 10.0
initial: {u: 6.1733, heading: 0.0}
nodes:
- package: vessel_sim
  executable: manoeuvre
  parameters: {manoeuvre: turning, rudder_angle: 20.0, side: port, execute_time: 10.0, rate: 2.0}
metrics: vessel_sim.metrics.ship:turning
plots: vessel_sim.plots.ship:manoeuvre
