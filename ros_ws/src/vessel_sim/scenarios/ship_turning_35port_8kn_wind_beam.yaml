# Container ship (TNO "Abel Tasman"), docs/ship.md#manoeuvres.
# Wind direction: where it comes FROM (Environment convention); initial course north.
description: 'Report section 4.2 case IV: wind on the port beam, 12 m/s true wind; 35 deg port turn at
  8 kn, 3 loops (wind drift of the loop centre)'
vessel: ship
duration: 3400.0
mode: lockstep
seed: 1
control_rate: 2.0
state_rate: 10.0
initial: {u: 4.1156, heading: 0.0}
environment:
  wind: {speed: 12.0, direction: 4.712389}
nodes:
- package: vessel_sim
  executable: manoeuvre
  parameters: {manoeuvre: turning, rudder_angle: 35.0, side: port, execute_time: 10.0, rate: 2.0}
metrics: vessel_sim.metrics.ship:turning
plots: vessel_sim.plots.ship:manoeuvre
