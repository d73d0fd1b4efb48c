# PC(H)-1 High Point, foilborne at 36 kt: Nagara (1974), "The Simulation of Hydrofoil Performance",
# NPS M.S. thesis; DSL listing L2067-L2213 of the seed OCR (docs/hydrofoil.md#source-study).
# Source units kept as "<number> <unit>" strings (converted to SI at load time). Tags: [R] read in
# the thesis, [I] inferred (reason given), [S] stand-in (not in the thesis), [P] project choice.
# Arms are from the CG in body axes: x forward, y starboard, z down.

model:
  mass: "8153.0 slug"               # [R] MASS = WEIGHT/G = 262527 lb / 32.2 ft/s^2 (L2067, L2074)
  inertia_xx: "601200 slug ft^2"    # [R] IXX
  inertia_yy: "4286000 slug ft^2"   # [R] IYY
  inertia_zz: "4174000 slug ft^2"   # [I] OCR "41 7400G": 4 174 000 (417 400 would give Izz < Ixx)
  speed: "60.0 ft/s"                # [R] UZERO = 36 kt with the listing's 1 kt = 6000 ft/h
                                    #     (UINIT = 36*2000*3/3600); the true 36 kn is 60.76 ft/s.
                                    #     Constant: u' = 0 as in the listing (IFLAG1 = 0)
  thrust: "3960.0 lb"               # [R] TX, constant body-x force; with u' = 0 it acts only through
  thrust_x: "-16.9 ft"              # [R] LXT (unused by the listing's moments; no effect here either)
  thrust_z: "17.7 ft"               # [R] LZT: pitch moment TX*LZT = +70 092 ft lb
  # foil panels: forward (centre) foil C; aft foil = mid section M + outboard panels P and S
  forward_area: "65.4 ft^2"         # [I] ACF = ACFP + ACFS = 2 x 32.7 ft^2: the listing uses ACF
                                    #     without declaring it; 65.4 reproduces every linear
                                    #     coefficient of the thesis (eqs. 3-9 to 3-24), 32.7 none
                                    #     (docs/hydrofoil.md#choices-where-the-source-is-lost)
  aft_mid_area: "76.0 ft^2"         # [R] AHF/AMF
  aft_outboard_area: "36.8 ft^2"    # [I] APF = 36.8; ASF printed 36.3, taken symmetric
  forward_x: "41.59 ft"             # [R] LXCF = LXCS
  forward_z: "15.5 ft"              # [R] LZCF
  aft_x: "-16.98 ft"                # [R] LXPF = LXSF = LXMF (LXPS printed -16.93, taken -16.98)
  aft_z: "17.14 ft"                 # [R] LZPF = LZSF = LZMF
  aft_outboard_y: "12.42 ft"        # [R] |LYPF| = LYSF, outboard panel centroids
  aft_strut_y: "8.0 ft"             # [R] |LYPS| = LYSS
  forward_incidence: "0.037111 rad" # [R] ALF (2.126 deg), fixed
  aft_incidence: "0.074269 rad"     # [R] ALM = ALP = ALS (4.255 deg), fixed
  # lift CL = CLa alpha + CLd delta + CL0 (alpha in rad, delta = flap; thesis text L1061-L1069)
  forward_cl_alpha: 5.15            # [R] per rad
  forward_cl_delta: "0.036 1/deg"   # [R] per flap degree (the thesis's delta is in degrees)
  forward_cl0: 0.13                 # [R] camber term of the forward foil
  aft_mid_cl_alpha: 5.15            # [R]
  aft_mid_cl_delta: "0.036 1/deg"   # [R]
  aft_outboard_cl_alpha: 4.10       # [R]
  aft_outboard_cl_delta: "0.018 1/deg"   # [R]
  # drag CD = CD0 + CDd delta: the thesis's linear fit (L1072-L1076) used for its transfer
  # functions; the listing's CD(alpha, delta) tables COEFCX/COEFMX/COEFOX are not in the seed [U]
  forward_cd0: 0.012                # [R]
  forward_cd_delta: "0.0015 1/deg"  # [R]
  aft_cd0: 0.02                     # [R] mid and outboard panels
  aft_cd_delta: "0.0028 1/deg"      # [R]
  flap_limit: "5 deg"               # [R] "flap angle was limited at +-5 deg" (L1360), applied to the
                                    #     deflection used for lift AND drag (the listing's
                                    #     defect fixed: docs/hydrofoil.md#flaps)
  flap_time_constant: 0.0           # [R] no servo dynamics in the listing (surface = command);
                                    #     > 0 [s] adds a first-order servo with a rate limit [P]
  flap_rate_limit: "60 deg/s"       # [P] used only when flap_time_constant > 0
  # struts: side force q (-2.15 beta) (4.25 ft x SE) (listing L2109), SE clamped at >= 0
  strut_chord: "4.25 ft"            # [I] the 4.25 ft factor of the strut side area
  strut_side_slope: -2.15           # [R] per rad of sideslip
  strut_force_point: 0.4            # [R] LZ_S = LZ_F - 0.4 SE (listing L2114)
  strut_drag_coefficient: 0.015     # [S] the drag tables CADS1/CFDS1 are lost; drag = q cd chord SE.
                                    #     0.015 is what the thesis's trim-moment term -14.29 U^2
                                    #     (L1146, read as the strut-drag moment [I]) implies for three
                                    #     struts at trim (4.0 and 5.64 ft wetted): 14.29 ft^3 /
                                    #     (4.25 ft x 223.5 ft^2); Hoerner-like section + spray drag

# Sensors (docs/hydrofoil.md#sensors). The thesis treats the height sensor as ideal and names the
# 2nd-order form wn^2/(s^2 + 2 zeta wn s + wn^2) of the rate gyros and accelerometers without
# numbers [U]; the values below are project choices [P]: well above the craft's modes
# (<= 7 rad/s) and the control bandwidth, as for the miniature rate gyros and servo
# accelerometers of the period. No noise: the thesis's runs are noise-free (add noise keys of
# vessel_sim/sensors/noise.py in a scenario to study it). Sampled at the control rate, 40 Hz
# (the listing's 0.025 s step).
sensors:
  height:
    type: range
    kind: height                    # to the LOCAL water surface below the sensor (H_HS)
    rate: 40.0
    position: ["68.0 ft", 0.0, 0.0] # [R] LXH forward of the CG; no vertical offset [I]
    min_range: 0.0
    max_range: "30 ft"              # [P] sonar/ultrasonic altimeter span
    field_of_view: "10 deg"         # [P] reported only
    radiation: ultrasound           # [R] "ultrasonic and sonar types"
  imu:
    type: imu
    rate: 40.0
    position: [0.0, 0.0, 0.0]       # at the CG (the thesis's lateral accelerometer is at the CG)
    gyro: {wn: 60.0, zeta: 0.7}             # [P] rate gyros, wn 60 rad/s (9.5 Hz)
    accelerometer: {wn: 40.0, zeta: 0.7}    # [P] accelerometers, wn 40 rad/s (6.4 Hz)
    attitude: {source: vertical_gyro}       # [R] vertical gyro: pitch and roll, ideal
    heading: {}                             # ideal heading (not used by the thesis's law)

# The thesis's constants for the world: rho = 2.0 slug/ft^3 (DENSE), g = 32.2 ft/s^2 (G).
environment:
  water_density: "2.0 slug/ft^3"    # [R]; ITTC sea water at 15 C would be 1.990
  gravity: "32.2 ft/s^2"            # [R]

# Foilborne at the thesis's reference: CG 11.5 ft above calm water (HREF2 = -11.5), level.
initial:
  down: "-11.5 ft"
  u: "60.0 ft/s"
