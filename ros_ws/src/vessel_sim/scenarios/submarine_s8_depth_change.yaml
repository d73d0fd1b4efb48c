# Source: Drurey (1975) L1514-1553, Figs III-15 to III-17 (docs/submarine.md#scenarios, S8): the
# final LQR design C = 10, D = 3000, E = 1 with the +-2 ft / +-10 deg error limiter and low-pass
# filtered plane orders; 20 ft deeper at t = 0, 15 kn, all tanks empty (the boat is light:
# asymmetry).
description: "S8 (thesis Figs III-15..17): 20 ft depth change at 15 kn, drurey1975 LQR (10, 3000, 1) with limiter and LPF (250 s)"
vessel: submarine
duration: 250.0
mode: lockstep
seed: 1
control_rate: 10.0
initial: {down: 152.4, u: 7.720584}          # 500 ft, 15 kn
nodes:
  - {package: vessel_control, executable: depth_pitch,
     parameters: {mode: drurey1975, C: 10.0, D: 3000.0, E: 1.0}}
setpoints:
  - t: 0.0                                   # 500 + 20 ft
    topic: setpoint/depth_pitch
    type: vessel_msgs/msg/DepthPitchSetpoint
    fields: {depth: 158.496, pitch: 0.0, speed: .nan}
metrics: vessel_sim.metrics.submarine:depth_pitch
plots: vessel_sim.plots.submarine:depth_pitch
