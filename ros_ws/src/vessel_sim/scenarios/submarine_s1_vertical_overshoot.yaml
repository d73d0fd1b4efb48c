# Source: Drurey (1975) L567-581, Figs II-4, II-5 (docs/submarine.md#scenarios, S1): the NSRDC
# vertical-plane overshoot used to validate the re-coded simulation. Stern planes +20 deg (dive) at
# t = 0 (at the plant's 5 deg/s: the thesis's plane rate is lost), reversed to -20 deg when the pitch
# reaches 5 deg bow down, then held (one reversal). Fairwater planes and rudder at 0.
description: "S1 (thesis Figs II-4, II-5): NSRDC vertical overshoot, stern planes 20 deg reversed at 5 deg pitch, 15 kn (50 s)"
vessel: submarine
mode: lockstep
seed: 1
control_rate: 10.0
duration: 50.0
initial: {down: 152.4, u: 7.720584}          # 500 ft, 15 kn, tanks empty, planes 0
nodes:
  - {package: vessel_control, executable: depth_pitch,
     parameters: {mode: overshoot, overshoot_plane_angle: 0.349066, overshoot_check_pitch: 0.0872665}}
metrics: vessel_sim.metrics.submarine:vertical_overshoot
plots: vessel_sim.plots.submarine:depth_pitch
