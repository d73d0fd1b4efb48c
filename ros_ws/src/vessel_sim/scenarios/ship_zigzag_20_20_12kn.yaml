# Container ship (TNO "Abel Tasman"), docs/ship.md#manoeuvres.
description: Zig-zag 20/20 at 12 kn, starboard first (overshoots, time to execute, period; IMO check)
vessel: ship
duration: 1370.0
mode: lockstep
seed: 1
control_rate: 2.0
state_rate: 10.0
initial: {u: 6.1733, heading: 0.0}
nodes:
- package: vessel_sim
  executable: manoeuvre
  parameters: {manoeuvre: zigzag, rudder_angle: 20.0, check_angle: 20.0, first_side: starboard, execute_time: 10.0,
    rate: 2.0}
metrics: vessel_sim.metrics.ship:zigzag
plots: vessel_sim.plots.ship:manoeuvre
