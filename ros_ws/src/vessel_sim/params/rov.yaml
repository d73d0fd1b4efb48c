# Harbour inspection ROV (docs/rov.md). Provenance tags: [read] printed in the seed,
# [RECON] reconstructed from a garbled seed, [CHOICE] a project choice (reason given).
# Plain numbers are SI; "<number> <unit>" strings are converted by vessel_sim/units.py.

model:
  mass_in_air: "80 kg"                # [read] weight in air 80 kg (gives W = m g)
  # Identified inertias including added mass. [CHOICE]
  # (docs/rov.md#choices-where-the-source-is-lost): 105 kg fits a surviving sway identification
  # row [RECON]; the others are lost in the OCR.
  inertia_surge: "105 kg"
  inertia_sway: "130 kg"
  inertia_heave: "140 kg"
  inertia_yaw: "12 kg m^2"
  # [CHOICE] not in the seed: box inertia of 80 kg over 1.0 x 0.8 x 0.5 m (5.9 and 8.3 kg m^2)
  # plus about 35 % added inertia.
  inertia_roll: "8 kg m^2"
  inertia_pitch: "11 kg m^2"

  # Direction-dependent drag, linear b [N s/m | N m s/rad] and quadratic c [N s^2/m^2 |
  # N m s^2/rad^2], on the velocity relative to the water. Values [read]; which pair belongs to
  # which direction is [RECON] (docs/rov.md#choices-where-the-source-is-lost). The seed's
  # "one side"/"other side" (sway) and "one way"/"other way" (yaw) rows are assigned to
  # starboard/port in table order [CHOICE].
  drag_surge_forward_linear: 4.26       # u > 0
  drag_surge_forward_quadratic: 46.07
  drag_surge_backward_linear: 9.55      # u < 0
  drag_surge_backward_quadratic: 62.26
  drag_sway_starboard_linear: 5.95      # v > 0
  drag_sway_starboard_quadratic: 514.57
  drag_sway_port_linear: 3.59           # v < 0
  drag_sway_port_quadratic: 327.89
  drag_heave_down_linear: 10.70         # w > 0 (FRD z down)
  drag_heave_down_quadratic: 219.71
  drag_heave_up_linear: 10.55           # w < 0
  drag_heave_up_quadratic: 63.49
  drag_yaw_starboard_linear: 1.76       # r > 0 (bow to starboard)
  drag_yaw_starboard_quadratic: 6.51
  drag_yaw_port_linear: 0.76            # r < 0
  drag_yaw_port_quadratic: 11.15

  # Constant disturbance terms n_i of docs/rov.md#per-axis-dynamics (tether and similar)
  # [CHOICE] none; the current is modelled explicitly through the relative velocity.
  disturbance_surge: "0 N"
  disturbance_sway: "0 N"
  disturbance_heave: "0 N"
  disturbance_yaw: "0 N m"

  # Roll/pitch: passively stable, buoyancy above gravity (docs/rov.md#roll-and-pitch)
  # [CHOICE values].
  net_buoyancy: "4.9 N"               # B - W: 0.5 kgf positive, so a dead vehicle surfaces slowly
  buoyancy_centre_height: "0.05 m"    # BG: righting moment B*BG = 39 N m/rad, roll period ~2.8 s
  # Linear parts give a damping ratio of about 0.2; quadratic parts of the order of the
  # identified yaw quadratic drag.
  damping_roll_linear: 7.0            # N m s/rad
  damping_roll_quadratic: 12.0        # N m s^2/rad^2
  damping_pitch_linear: 8.0
  damping_pitch_quadratic: 15.0
  # Horizontal drag centre of pressure above the CG (CG kept low in an open frame): the
  # 0.3 m/s cross current then heels the vehicle by about 3 deg.
  drag_centre_height: "0.05 m"

  # Thrusters, one entry each (docs/rov.md#layout-and-configuration-matrix): body FRD position
  # [m] and unit direction of a positive thrust, thrust limits, and the shaft model's constants
  # (vessel_sim/models/thrusters.py builds the configuration matrix from them).
  # The slides' distribution table fixes the layout: F1/F2 horizontal, ahead, on lateral arms
  # L3 (port) and L4 (starboard); F3/F4 in the transverse plane, inclined by e below the
  # horizontal, pushing to port/starboard and down. [CHOICE]
  # (docs/rov.md#choices-where-the-source-is-lost): L3 = L4 = 0.30 m, e = 45 deg. Note: the
  # seed's voltage table has heave/surge = 0.866 (would mean e = 60 deg) and yaw/surge = 0.185 m
  # (L3 + L4 = 0.37 m), but sway/surge = 0.25 contradicts e = 60 deg (cos 60 = 0.5), so the
  # table does not fix the geometry and the choice is kept. F3/F4 sit on their axes one arm
  # (0.30 m) from the roll axis, a "V" under the frame [CHOICE]: their axes pass through the
  # roll axis and all four act at the CG's height and x, so the set loads surge, sway, heave and
  # yaw only, the four degrees of freedom the seed models.
  # Limits [CHOICE] (docs/rov.md#thrust-and-limits): about 100 N ahead from the 1 hp rating;
  # astern 70 % (reverse_thrust_ratio). Momentum theory with D = 0.15 m needs 166 W ideal shaft
  # power for 100 N; with a figure of merit ~0.5 and drive losses that is consistent with a 1 hp
  # (746 W) motor.
  thrusters:
    - name: F1_port_horizontal
      position: [0.0, -0.30, 0.0]       # L3 to port of the centre line
      direction: [1.0, 0.0, 0.0]        # ahead
      thrust_min: "-70 N"
      thrust_max: "100 N"
      # Shaft model (docs/rov.md#shaft-dynamics-and-speed-loop, #thrust-and-limits), the same
      # for the four thrusters:
      dynamics: &shaft
        # [CHOICE] below 1 N the drive does not turn the propeller (the seed's smallest measured
        # thrust is 0.78 N per thruster at 0.7 V).
        dead_band: "1.0 N"
        # Momentum-theory thrust T = 2 rho A (k1 u + k2 D W)(k1 u + k2 D W - u) [RECON in the
        # seed]:
        propeller_diameter: "0.15 m"          # [CHOICE]
        induced_velocity_coefficient: 0.08    # k2 [CHOICE]: 100 N at 138 rad/s (1320 rpm) at
        #                                       bollard pull
        advance_coefficient: 0.3              # k1 [CHOICE]: thrust zero at J = u/(n D) ~ 1.26
        reverse_thrust_ratio: 0.7             # [CHOICE] astern / ahead thrust at equal speed
        # Motor W' = k_v V - k_q W|W|. [CHOICE] k_v/k_q puts the steady thrust at 3.0 V at 34.4 N
        # per thruster (seed's table: 68.67 N surge from two thrusters). The seed's equation
        # makes steady thrust proportional to V, while its table rises like V^2.5, so the
        # low-voltage rows are not reproduced (1.0 V: 11.5 N per thruster against 1.96 N).
        motor_kv: 33.0            # rad/s^2 per V
        motor_kq: 0.015           # 1/rad: open-loop time constant 1/(2 k_q W) = 0.24 s at 100 N
        # Local speed loop (thrust demand -> voltage): small-signal time constant
        # 1/(k_w + 2 k_q |W|) = 0.33 s near zero, 0.14 s at full thrust [CHOICE].
        speed_loop_gain: 3.0      # 1/s
        drive_voltage_max: 10.0   # V [CHOICE]: 100 N needs 8.7 V steady
    - name: F2_starboard_horizontal
      position: [0.0, 0.30, 0.0]        # L4 to starboard
      direction: [1.0, 0.0, 0.0]        # ahead
      thrust_min: "-70 N"
      thrust_max: "100 N"
      dynamics: *shaft
    - name: F3_port_inclined
      # (0, -cos e, sin e): to port and down; 0.30 m out along it (0.30 cos e, 0.30 sin e)
      position: [0.0, -0.21213203435596426, 0.21213203435596423]
      direction: [0.0, -0.7071067811865476, 0.7071067811865475]
      thrust_min: "-70 N"
      thrust_max: "100 N"
      dynamics: *shaft
    - name: F4_starboard_inclined
      # (0, cos e, sin e): to starboard and down
      position: [0.0, 0.21213203435596426, 0.21213203435596423]
      direction: [0.0, 0.7071067811865476, 0.7071067811865475]
      thrust_min: "-70 N"
      thrust_max: "100 N"
      dynamics: *shaft

  # Tether (docs/rov.md#tether): a straight cable of tether_length from its surface end (at the
  # surface, tether_surface_north/east in the world's NED frame) towards the vehicle; the normal
  # (cross-flow) drag on each element's velocity through the water, the share of a line pinned at
  # the surface end acting on the vehicle at the CG. tether_length 0 switches it off.
  tether_length: "130 m"              # [read] the report's tether, taken fully paid out
  # [CHOICE] the slides give no tether data. A neutrally buoyant tether typical of inspection ROVs:
  # VideoRay "Neutral" tether, 11.18 +- 0.50 mm (VideoRay knowledge base, "Tether specifications";
  # their thinnest is 8.18 mm, Blue Robotics Fathom 7.6 mm). The thick one, because this
  # vehicle's four 1 hp thrusters draw up to 2.2 kW (220 VAC 10 A) through it.
  tether_diameter: "11.18 mm"
  # [CHOICE] normal drag coefficient of an unfaired cable, 1.2 (Marine Technology Society ROV
  # Committee, "Drag", rov.org: about 1.2 unfaired, 0.5-0.6 hair-faired); a circular
  # cylinder in cross-flow at Re = 1e3-1e4 (a 11 mm cable at 0.1-1 m/s) has 1.0-1.2. Measured ROV
  # tethers can reach 2.0 (Kojima et al., as quoted by Blue Robotics); not used.
  tether_drag_coefficient: 1.2
  # [CHOICE] where the tether leaves the surface: a support boat 130 m astern of the origin
  # (a vehicle at 5 m depth there has its tether taut and straight, heading north it runs
  # across a current along the east-west quay of rov_station_keeping). Scenarios set their own.
  tether_surface_north: "-129.9 m"
  tether_surface_east: "0 m"

# Sensors (docs/rov.md#sensors; noise model in vessel_sim/sensors/noise.py). The seed's accuracies
# "+-X" are read as 2-sigma white-noise bounds (sigma = X / 2), bias terms off unless stated
# [CHOICE]. Mounting positions are not in the seed [CHOICE]; sensor axes are the body axes.
sensors:
  imu:
    type: imu
    topic: imu/data
    frame_id: imu_link
    rate: 100.0
    position: [0.0, 0.0, 0.0]
    # [CHOICE] the seed names no rate gyro or accelerometer: the MEMS-grade defaults of UUV
    # Simulator's IMU plugin (its urdf/imu_snippets.xacro;
    # docs/rov.md#imu-inclinometer-and-compass), Kalibr units:
    # density [unit*sqrt(s)], bias_walk [unit/sqrt(s)], Gauss-Markov bias_tau [s], turn-on bias.
    gyro: {density: 3.394e-4, bias_walk: 3.8785e-5, bias_tau: 1000.0, turn_on_bias: 0.0087}
    accelerometer: {density: 0.004, bias_walk: 0.006, bias_tau: 300.0, turn_on_bias: 0.196}
    # [read] electrolytic inclinometer, +-15 deg range (maximum 35 deg), accuracy +-2 deg as
    # printed (OCR "+2 deg", could be +-0.2); gravity-referenced, saturates at the range.
    attitude: {source: inclinometer, accuracy: "2 deg", range: "15 deg"}
    # [read] flux-gate compass, accuracy +-5 deg as printed (OCR "+5 deg", could be +-0.5),
    # valid for tilt < 20 deg (orientation reported invalid beyond).
    heading: {accuracy: "5 deg", max_tilt: "20 deg"}
  pressure:
    type: pressure
    topic: pressure
    frame_id: pressure_link
    rate: 10.0
    position: [0.0, 0.0, 0.0]
    full_scale: "300 psi"       # [read]; taken as absolute (psia): saturates 195.7 m deep
    accuracy: 0.005             # [read] +-0.5 % of full scale -> sigma 5.17 kPa (0.51 m)
    quantum: "31.56 Pa"         # [CHOICE] 16-bit conversion of the full scale
  dvl:
    type: dvl
    topic: dvl
    frame_id: dvl_link
    altitude_topic: altitude    # the DVL's altitude as a sensor_msgs/Range
    rate: 5.0                   # [CHOICE] bottom-track ping rate
    position: [0.0, 0.0, 0.25]  # [CHOICE] under the frame (0.5 m high)
    mode: bottom
    min_altitude: "1 m"         # [read] 1200 kHz, altitude 1-200 m
    max_altitude: "200 m"
    velocity:
      precision: 0.003          # [read] 0.3 cm/s at V = 1.0 m/s, one-sigma single-ping
      precision_speed: 1.0
      precision_floor: 0.001    # [CHOICE] 0.1 cm/s at rest: sigma = 0.001 + 0.002 |v|
      scale_error: 0.002        # [read] accuracy +-0.4 %, read as 2 sigma
      quantum: 0.001            # [CHOICE] 1 mm/s output resolution
    # [CHOICE] ds_sim's DVL beam range sigma 0.1 m averaged over four beams
    # (docs/rov.md#dvl-and-altitude).
    altitude: {sigma: 0.05, quantum: 0.01}
    field_of_view: "60 deg"     # four beams 30 deg off vertical (Janus)
  range:
    type: range
    kind: forward               # along the body x axis to the structure (environment walls)
    topic: range
    frame_id: sonar_link
    rate: 10.0
    position: [0.5, 0.0, 0.0]   # [CHOICE] at the bow of the 1.0 m frame
    min_range: "0.3 m"          # [CHOICE] single-beam echo sounder blanking distance
    max_range: "50 m"
    field_of_view: "6 deg"      # [CHOICE] reported only (narrow-beam geometry)
    radiation: ultrasound
    sigma: 0.05                 # [CHOICE] not in the seed
    quantum: 0.01
