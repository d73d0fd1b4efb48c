# Source: Drurey (1975) L653-657, Figs II-9, II-10 (S3): planes fixed, auxiliary tank pumped to
# sea. Amount and rate are not stated: 2000 lb at 3860 lb/min is assumed [INFER]
# (docs/submarine.md#scenarios).
description: "S3 (thesis Figs II-9, II-10): pump 2000 lb from the auxiliary tank to sea, planes fixed (250 s)"
vessel: submarine
mode: lockstep
seed: 1
control_rate: 10.0
duration: 250.0
initial: {down: 152.4, u: 7.720584}          # 500 ft, 15 kn, tanks empty, planes 0
commands:
  - {t: 0.0, topic: cmd/ballast, type: vessel_msgs/msg/BallastCommand,
     fields: {lineup: 1, rate_fraction: 1.0}}
  - {t: 31.088, topic: cmd/ballast, type: vessel_msgs/msg/BallastCommand,
     fields: {lineup: 0, rate_fraction: 1.0}}   # 2000 lb at 3860 lb/min (assumed)
metrics: vessel_sim.metrics.submarine:open_loop
plots: vessel_sim.plots.submarine:trim
