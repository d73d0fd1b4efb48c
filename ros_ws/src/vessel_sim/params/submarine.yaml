# Submarine of Drurey (1975), "Automatic Control of Submarine Depth, Pitch and Trim", NPS MSEE thesis.
# Equations: Gertler & Hagen (1967) NSRDC 2510 as in the thesis appendix
# (docs/submarine.md#equations-of-motion).
#
# PROVENANCE. The thesis's hull particulars and all coefficients are lost
# (docs/submarine.md#source-study). This file uses the substitute of
# docs/submarine.md#substitute-hull-and-coefficients: the NPS AUV II set of Healey & Lienard
# (1993), "Multivariable sliding mode control for autonomous diving and steering of unmanned
# underwater vehicles", IEEE J. Oceanic Eng. 18(3):327-339, with values as listed in Fossen's MSS
# toolbox `npsauv.m` (L = 5.3 m, m = 5443 kg, W = B = 53.4 kN, zG = 0.061 m, Iy = Iz = 13587 kg
# m^2).
# Primed coefficients are scale-free (deeply submerged, no free surface), so the set is scaled to a
# full-size boat by choosing the length only: l = 150 ft gives, with the set's m' = 0.0713, a
# submerged displacement of 7.7e6 lb = 3,460 long tons (the size class of 1960s US attack
# submarines, e.g. Skipjack ~3,500 t submerged) [choice]. Speed 15 kn = 25.33 ft/s (thesis L558,
# L1438); rho = 2 slug/ft^3 (thesis L376-378).
# Tags: [HL93] value from the NPS AUV set; [HL93-derived] computed from it (formula given);
# [thesis] read from the thesis; [choice] this project's choice (reason given); 0 [absent] a term of
# the G&H/thesis form the set does not carry (kept at zero, faithful to the equation structure).
model:
  length: 150 ft                 # l [choice, see above]
  water_density: 2 slug/ft^3     # [thesis L376-378]
  design_speed: 25.33 ft/s       # u_c default, 15 kn [thesis L558, L1438]
  eta_min_speed: 1 ft/s          # eta = u_c/max(u, this): keeps eta finite when stopped [choice]
  m_prime: 0.071337              # [HL93-derived] 5443 kg / (0.5 * 1025 * 5.3^3)
  Ix_prime: 9.509e-4             # [HL93-derived] 2038 / (0.5 * 1025 * 5.3^5); products neglected
  Iy_prime: 6.3395e-3            # [HL93-derived] 13587 / (0.5 * 1025 * 5.3^5)   (principal axes,
  Iz_prime: 6.3395e-3            # [HL93-derived] 13587 / (0.5 * 1025 * 5.3^5)    thesis L3251)
  zB_prime: -0.011509            # [HL93-derived] CB above CG: -zG/L = -0.061/5.3 (BG = 1.73 ft)
  # Variable ballast: auxiliary tank at the CG [thesis L609-610]; trim tank positions are lost
  # (Fig II-6), +-0.4 l is within the usual +-0.35-0.45 l
  # (docs/submarine.md#hull-scaling-and-actuators) [choice].
  tank_x_prime: [0.0, 0.4, -0.4]  # auxiliary, forward trim, after trim (x/l, + forward)
  pump_rate: 3860 lb/min          # the only pump rate the thesis quotes (L639, "pump from Program #2")
  # Surfaces: limits/rates are lost. +-25 deg and 5 deg/s are modern defaults
  # (docs/submarine.md#hull-scaling-and-actuators) [choice] (the thesis's overshoot manoeuvre
  # needs +-20 deg); the 0.1 s first-order lag is the actuator time constant of MSS npsauv.m
  # [HL93 implementation].
  stern_planes: {limit: 25 deg, rate: 5 deg/s, time_constant: 0.1 s}
  fairwater_planes: {limit: 25 deg, rate: 5 deg/s, time_constant: 0.1 s}
  rudder: {limit: 25 deg, rate: 5 deg/s, time_constant: 0.1 s}
  # Propulsion (docs/submarine.md#propulsion): the four (a, b, c, d) sets and k1..k3 are lost.
  # The NPS set's propulsion is X = h l^2 u^2 Cd0 (eta|eta| - 1) with Cd0 = 0.00385 [HL93], i.e.
  # X'uu = -Cd0 and a thrust h l^2 Cd0 u_c^2 in every regime (a1 = a2 = 0, a3 = Cd0); equal sets
  # make the breakpoints immaterial. The other X terms then set u slightly off u_c: above it in
  # S4 (X'ww > 0), where the thesis says "slightly lower".
  propulsion:
    breakpoints: [0.5, 1.0, 2.0]
    sets: [[0.0, 0.0, 0.00385], [0.0, 0.0, 0.00385], [0.0, 0.0, 0.00385], [0.0, 0.0, 0.00385]]
  coefficients:
    # ---- X (surge) ----
    Xqq: -1.5e-2        # [HL93]
    Xrr: 4.0e-3         # [HL93]
    Xrp: 7.5e-4         # [HL93] Xpr
    Xudot: -7.6e-3      # [HL93]
    Xvr: 2.0e-2         # [HL93]
    Xwq: -2.0e-1        # [HL93] (npsauv moves the rigid-body m w q to the right: (Xwq - m))
    Xuu: -3.85e-3       # [HL93-derived] -Cd0 of the NPS propulsion model (see propulsion)
    Xvv: 5.3e-2         # [HL93]
    Xww: 1.7e-1         # [HL93]
    Xdrdr: -1.0e-2      # [HL93]
    Xdsds: -1.0e-2      # [HL93]
    Xdbdb: -1.0e-2      # [choice] the set has no bow-plane drag term; taken equal to Xdsds
    Xvv_eta: 0.0        # [absent]
    Xww_eta: 0.0        # [absent]
    Xdsds_eta: -1.6e-3  # [HL93] Xdsdsn
    Xdrdr_eta: 0.0      # [absent]
    # ---- Y (sway) ----
    Yrdot: 1.2e-3       # [HL93]
    Ypdot: 1.2e-4       # [HL93]
    Ypq: 4.0e-3         # [HL93]
    Yp|p|: 0.0          # [absent]
    Yvdot: -5.5e-2      # [HL93]
    Ywp: 2.3e-1         # [HL93]
    Yv|r|: 0.0          # [absent]
    Yr: 3.0e-2          # [HL93]
    Y|r|dr: 0.0         # [absent]
    Yp: 3.0e-3          # [HL93]
    Yr_eta: 0.0         # [absent]
    Y*: 0.0             # [choice] no lateral asymmetry (the thesis only reports vertical-plane ones)
    Yv: -1.0e-1         # [HL93]
    Yv|v|: -5.0e-2      # [HL93-derived] cross-flow drag -Cdy*Hx/L = -0.5*0.53/5.3 of npsauv.m
    Ydr: 2.7e-2         # [HL93]
    Ydr_eta: 0.0        # [absent]
    Yv_eta: 0.0         # [absent]
    Yv|v|_eta: 0.0      # [absent]
    Ywv: 6.8e-2         # [HL93] Yvw
    # ---- Z (heave) ----
    Zqdot: -6.8e-3      # [HL93]
    Zrr: -7.4e-3        # [HL93]
    Zrp: 6.7e-3         # [HL93] Zpr
    Zwdot: -2.4e-1      # [HL93]
    Zvr: 4.5e-2         # [HL93]
    Zvp: -4.8e-2        # [HL93] (Delta Z'vp lumped in, docs/submarine.md#hydrodynamic-force-terms)
    Zq: -1.4e-1         # [HL93]
    Z|q|ds: 0.0         # [absent]
    Zw|q|: 0.0          # [absent]
    Zq_eta: -2.9e-3     # [HL93] Zqn
    # Asymmetry [choice, reconstructed]: the thesis's boat is light and pitches up with zero planes
    # (L658-665) and holds depth with about -4 deg of fairwater (L1563-1568, L1586-1590). Z* and M*
    # are set so that level flight at 15 kn with zero ballast needs db0 = -4 deg and ds0 = +0.5 deg:
    # Z* = -(Zdb db0 + Zds ds0), M* = -(Mdb db0 + Mds ds0). The split is lost; with this set the boat
    # pitches up in steady zero-plane flight only for ds0 > 0.1 deg (the Munk moment Mw of a light
    # boat's upward heave velocity pitches the bow down) and stays light only for ds0 < 1.4 deg.
    # About 17,000 lb of auxiliary water and 15,300 lb moved aft->forward trim it out at 15 kn.
    Z*: -1.17810e-3
    Zw: -3.0e-1         # [HL93]
    Zw|w|: -6.0e-2      # [HL93-derived] cross-flow drag -Cdz*Bx/L = -0.6*0.53/5.3 of npsauv.m
    Z|w|: 0.0           # [absent]
    Zww: 0.0            # [absent]
    Zvv: -6.8e-2        # [HL93]
    Zds: -7.3e-2        # [HL93]
    Zdb: -2.6e-2        # [HL93] 2 x Zdb2 (port + starboard bow planes lumped as fairwater planes)
    Zw_eta: -5.1e-3     # [HL93] Zwn
    Zw|w|_eta: 0.0      # [absent]
    Zds_eta: -1.0e-2    # [HL93] Zdsn
    # ---- K (roll) ----
    Kpdot: -1.0e-3      # [HL93]
    Kqr: 1.7e-2         # [HL93]
    Krdot: -3.4e-5      # [HL93]
    Kp|p|: 0.0          # [absent]
    Kp: -1.1e-2         # [HL93]
    Kr: -8.4e-4         # [HL93]
    Kvdot: 1.2e-4       # [HL93]
    Kwp: -1.3e-4        # [HL93]
    K*: 0.0             # [choice] no roll asymmetry
    Kv: 3.1e-3          # [HL93]
    Kv|v|: 0.0          # [absent]
    Kvw: -1.9e-1        # [HL93]
    Kdr: 0.0            # [absent]
    # ---- M (pitch) ----
    Mqdot: -1.7e-2      # [HL93]
    Mrr: 2.9e-3         # [HL93]
    Mrp: 5.0e-3         # [HL93] Mpr (Delta M'rp lumped in)
    Mq: -6.8e-2         # [HL93] Muq
    M|q|ds: 0.0         # [absent]
    M|w|q: 0.0          # [absent]
    Mwdot: -6.8e-3      # [HL93]
    Mvr: 1.7e-2         # [HL93]
    Mvp: 1.2e-3         # [HL93]
    Mq_eta: -1.6e-3     # [HL93] Mqn
    M*: 8.46485e-4      # [choice, reconstructed] see Z* above (bow-up: pitches up with zero planes)
    Mw: 1.0e-1          # [HL93] Muw
    Mw|w|: 0.0          # [HL93-derived] the symmetric cross-flow integral gives no pure-w moment
    M|w|: 0.0           # [absent]
    Mww: 0.0            # [absent]
    Mvv: -2.6e-2        # [HL93]
    Mds: -4.1e-2        # [HL93]
    Mdb: 7.0e-3         # [HL93] 2 x Mdb2 (bow planes lumped)
    Mw_eta: -2.9e-3     # [HL93] Mwn
    Mw|w|_eta: 0.0      # [absent]
    Mds_eta: -5.2e-3    # [HL93] Mdsn
    # ---- N (yaw) ----
    Nrdot: -3.4e-3      # [HL93]
    Npq: -2.1e-2        # [HL93]
    Npdot: -3.4e-5      # [HL93]
    Nr: -1.6e-2         # [HL93]
    N|r|dr: 0.0         # [absent]
    N|v|r: 0.0          # [absent]
    Np: -8.4e-4         # [HL93]
    Nvdot: 1.2e-3       # [HL93]
    Nwp: -1.7e-2        # [HL93]
    Nr_eta: 0.0         # [absent]
    N*: 0.0             # [choice] no yaw asymmetry
    Nv: -7.4e-3         # [HL93]
    Nv|v|: 0.0          # [absent]
    Ndr: -1.3e-2        # [HL93] (positive G&H rudder turns the bow to port; ROS sign is opposite)
    Ndr_eta: 0.0        # [absent]
    Nv_eta: 0.0         # [absent]
    Nv|v|_eta: 0.0      # [absent]
    Nwv: -2.7e-2        # [HL93] Nvw
  # Not carried (docs/submarine.md#hydrodynamic-force-terms): vortex-shedding (F'y)VS, (F'z)VS
  # (form lost; only near alpha = -90 deg), the u/U large-angle factors (u/U ~ 1 here), and the
  # terms the thesis's equations lack (X'q ds, Y'vq, K'pq, ...) even where the NPS set has them.

initial:
  down: 500 ft                   # the thesis measures depth from the start point; 500 ft keeps
  u: 25.33 ft/s                  #   the boat clear of the surface for the 240 ft free rise runs

# Sensors (docs/submarine.md#sensors): the thesis describes no sensor noise or dynamics; its laws
# use depth, pitch, heave velocity (or depth rate), pitch rate, speed, plane angles and tank levels.
# The figures below are [choice]s of a modern fit, small enough that the trim controller's
# 0.02-0.08 ft/s and 0.0008 rad/s dead zones stay meaningful. Plane angles and tank contents are
# the `actuators` topic (plane-angle indicators and tank-level gauges, exact).
sensors:
  pressure:                      # hull depth gauge at the CG
    type: pressure
    topic: pressure
    frame_id: pressure_link
    rate: 10.0
    position: [0.0, 0.0, 0.0]
    full_scale: 1500 psi         # ~1,050 m: beyond any depth of these manoeuvres [choice]
    sigma: 20.0                  # [Pa] ~2 mm of water, white [choice]
  imu:                           # vertical gyro + rate gyros + accelerometer, at the CG
    type: imu
    topic: imu/data
    frame_id: imu_link
    rate: 10.0
    position: [0.0, 0.0, 0.0]
    gyro: {sigma: 5.0e-5}                    # [rad/s] navigation-grade rate gyro [choice]
    accelerometer: {sigma: 1.0e-3}           # [m/s^2] [choice]
    attitude: {source: vertical_gyro, sigma: 1.0e-4}   # [rad] (0.006 deg) [choice]
    heading: {sigma: 1.0e-3}                 # gyro compass [rad] [choice]
  dvl:                           # electromagnetic speed log: surge through the water
    type: dvl
    topic: dvl
    frame_id: dvl_link
    rate: 10.0
    position: [0.0, 0.0, 0.0]
    mode: water
    axes: x
    velocity: {sigma: 0.01}      # [m/s] [choice]
