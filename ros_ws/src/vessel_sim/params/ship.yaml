# Container ship t.s.s. "Abel Tasman" (TNO report: Brummer, van de Voorde, van Wijk, Glansdorp,
# "Simulation of the steering and manoeuvring characteristics of a second generation container
# ship"). Source of every number: the report ("L<n>" = line of its OCR seed, "eq." its
# equations); the model and each value's provenance: docs/ship.md, cited below by section. [R]
# read, [R~] read through OCR noise, [I] inferred, [X] lost in the source: stand-in, chosen here.
model:
  # --- particulars (L1437-1447; docs/ship.md#parameters) --------------------------------------
  length: "210 m"                 # L_pp [R~]
  breadth: "30.5 m"               # [R]
  draught: "10.62 m"              # mean, station 10 [R]
  block_coefficient: 0.617        # [R]; m = rho C_B L B T (report eq. 4)
  gyration_ratio_z: 0.254         # i_z / L [R~]
  water_density: "1025 kg/m^3"    # not printed [I] (docs/ship.md#other-choices)
  # --- hull polynomial (docs/ship.md#normalisation): report normalisation 1/2 rho L T u^2
  # (X, Y) and 1/2 rho L^2 T u^2 (N). A coefficients as printed; B, C as printed in the x10^3
  # table.
  A1: -0.01792                    # X_udot = -0.1 m' [R~]
  A2: -0.00914                    # resistance X_uu; minus lost in the OCR [R magnitude, I sign]
  A3: 0.0                         # "A3 = A4 = A5 = 0" [R]
  A4: 0.0
  A5: 0.0
  table_scale: 1.0e-3             # "value x 10^3" column header [I, docs/ship.md#parameters:
                                  # only scale giving positive added masses]
  m_minus_B1: 339.24              # m' - B1 [R~]
  B2: -12.74                      # Y_rdot [R~]
  B3: -220.0                      # Y_v [X -> I]: the printed "1982" (-19.82) makes the ship
                                  # course-unstable, contradicting the report
                                  # (docs/ship.md#linear-sway-damping-b3). Chosen -220, inside
                                  # the range -198 (the digits "1982" read as 198.2) ... -271
                                  # (Clarke 1983); Son & Nomoto scaled to this ship: -239.
                                  # Fixed, not tuned.
  B4: -2195.60                    # Y_vvv, "-2,1-95.60": one digit uncertain [R~]
  B5_minus_m: -134.47             # B5 - m' [R~] -> Y_r = +44.75
  B6: -67.98                      # Y_rrr [R~]
  B7: 0.0                         # Y_vvr [R~]
  B8: -359.82                     # Y_vrr [R~]
  mu_minus_C1: 22.14              # mu'_z - C1 [R~]
  C2: -9.33                       # N_vdot [R~]
  C3: -117.61                     # N_v [R]
  C4: 0.0                         # N_vvv [R~]
  C5: -39.60                      # N_r [R]
  C6: -11.74                      # N_rrr [R]
  C7: -420.33                     # N_vvr [R]
  C8: 0.0                         # N_vrr [R~]
  low_speed_limit: "1.0 m/s"      # guard (not in the report, docs/ship.md#low-speed-guard): the 1/u
                                  # terms and the u-normalisation use max(|u_r|, this); exact
                                  # above 2 kn
  # --- astern resistance (docs/ship.md#astern-resistance) -------------------------------------
  # [X] The report's A2 comes from ahead towing tests; it says nothing of sternway. Astern the
  # model uses the longitudinal current load of a ship of UFC 4-159-03 "Design: Moorings"
  # (US DoD, 2005, sect. 4-5.2, eqs. 15-20, after NCEL TN-1634 STATMOOR): 1/2 rho u^2 (C_xcb B T +
  # C_F S), C_F the ITTC-57 line, S = 1.7 T L + V/T (Denny-Mumford; L_wL taken as L_pp). Its
  # third term, the drag of a locked propeller, is left out: the turning propeller's force is
  # the four-quadrant model's. About 2.2 times the ahead value at the same speed.
  astern_form_drag_coefficient: 0.1  # C_xcb [R of UFC 4-159-03]
  water_kinematic_viscosity: 1.18831e-6   # m^2/s, sea water at 15 deg C (ITTC 7.5-02-01-03) [I]
  # --- propeller and interaction (docs/ship.md#propeller) -------------------------------------
  propeller_diameter: "7.0 m"     # [R]
  propeller_pitch_ratio: 1.0      # report: "B5-75 with pitch ratio 1.0" curves were used
  propeller_area_ratio: 0.75      #   (L1601-1607), not the actual P/D 0.935, A_E/A_0 0.78
  propeller_blades: 5
  # Curves [X]: first quadrant = Oosterveld & van Oossanen (1975) B-series polynomials at the
  # values above; other quadrants = one sinusoid in beta = atan2(V_A, 0.7 pi n D) through the
  # polynomial's bollard and zero-thrust points (models/propeller_4q.py).
  wake_fraction: 0.25             # [R~]
  thrust_deduction: 0.175         # [R]; 0 under negative thrust (L1525-1533)
  # --- rudder (docs/ship.md#rudder) -----------------------------------------------------------
  rudder_area: "44.4 m^2"         # [R]
  rudder_aspect_ratio: 1.87       # [R]
  rudder_lever: "101.8 m"         # c.g. to 50 % of mean chord, stock at the AP assumed [I]
  # Section curves [X] (figs. 8-9 lost): straight line to the report's C_L,max = 0.67 at 23 deg
  # (ref. [2], L1627-1633), i.e. slope 1.67 /rad, the low end of the 1.7-2.8 range of
  # low-aspect-ratio rudders and the only line that passes through the report's stall point;
  # post-stall a flat plate C_N = 1.15 sin(alpha) (1.1-1.2 usual), reached over 5 deg; C_D0
  # 0.012 for a 23 % thick section; induced drag with Oswald factor 0.9.
  rudder_cl_max: 0.67
  rudder_stall_angle: "23 deg"
  rudder_stall_blend: "5 deg"
  rudder_cn_max: 1.15
  rudder_cd0: 0.012
  rudder_oswald_efficiency: 0.9
  # --- steering gear, eq. 26 (docs/ship.md#steering-gear) -------------------------------------
  steering_band: "4.5 deg"        # k_req = (delta_req - delta)/4.5 deg [R~]
  steering_valve_lag: "0.2 s"     # T_k [R]
  steering_valve_rate_limit: 0.33 # 1/s, "33 per cent per second" as read (perhaps 333 %/s with a
                                  # lost digit: docs/ship.md#known-limits) [R]
  rudder_rate_max: "2.32 deg/s"   # [R]
  rudder_angle_max: "35 deg"      # [R]
  # --- steam turbine, shaft, steam servo, eqs. 21-25 (docs/ship.md#steam-turbine-and-shaft) ---
  turbine_torque_max_ahead: "2137403 N m"    # [R]
  turbine_speed_max_ahead: "110 rpm"         # [R]
  turbine_slope_ahead: 1.0                   # Goodwin a [R~]
  turbine_torque_max_astern: "1711690 N m"   # [R]
  turbine_speed_max_astern: "66 rpm"         # [R]
  turbine_slope_astern: 0.5                  # [R~]
  shaft_friction_coefficient: 24329.12       # N m/(rev/s)^2: Q_F = 24329.12 n|n| [I]
  shaft_inertia: "1001297 kg m^2"            # incl. 25 % added inertia [R~]
  steam_time_constant: "5.0 s"               # [R]
  steam_rate_limit: 0.1                      # 1/s, 10 %/s [R]
  # engine_order command = requested steam fraction c_req (full astern -1); the telegraph
  # table is lost [X].
  # --- windage (docs/ship.md#wind): single lateral area S_w and arm L as in the report ---------
  lateral_windage_area: "3401.6 m^2"         # S_w [R]
  # Coefficients [X] (figs. 10-12 lost): Blendermann (1994) "container ship, loaded"
  # (docs/ship.md#wind; MSS blendermann94.m): CD_t 0.90, CD_l,AF 0.55, delta 0.40. Frontal area
  # not in the report: B x 21.3 m assumed; lateral centroid at the c.g. (s_L = 0).
  wind_cd_transverse: 0.90
  wind_cd_longitudinal: 0.55
  wind_cross_force_parameter: 0.40
  frontal_windage_area: "650 m^2"
  windage_centroid_x: "0 m"

# The report's bridge instruments are lost (its section 5); the set below is what its model
# implies (docs/ship.md#sensors), with typical modern figures [I]: gyro compass heading and rate
# of turn, a two-axis Doppler log in water track, GNSS, a mast-head anemometer. Accuracies "+-X"
# are 2 sigma.
sensors:
  imu:                            # gyro compass + rate-of-turn gyro
    type: imu
    topic: imu/data
    rate: 10
    gyro: {sigma: "0.01 deg/s"}   # rate of turn
    attitude: {source: vertical_gyro, sigma: "0.05 deg"}   # the 3-DOF model has no roll/pitch
    heading: {accuracy: "0.2 deg"}                          # gyro compass
  dvl:                            # Doppler speed log, water track, longitudinal + transverse
    type: dvl
    topic: dvl
    rate: 2
    mode: water
    axes: xy
    velocity: {precision_floor: "0.05 m/s", precision: "0.15 m/s", precision_speed: "10 m/s"}
  gnss:
    type: gnss
    topic: fix
    rate: 1
    origin: {latitude_deg: 51.98, longitude_deg: 3.9, altitude: 0.0}   # off Hook of Holland
    horizontal: {sigma: "1.5 m"}
    vertical: {sigma: "3.0 m"}
  anemometer:                     # mast head, 40 m above the c.g. (position not in the report)
    type: anemometer
    topic: wind
    rate: 1
    position: [0.0, 0.0, -40.0]
    speed: {accuracy: "0.5 m/s"}
    angle: {accuracy: "3 deg"}
