# Validation statements: hydrofoil (Nagara 1974 thesis, PC(H)-1 High Point).
# Fixed before anything was measured (scripts/validate; schema in validation/README.md).
# Each row: one quantitative statement of the source as the project's documents give it, the
# run or library extractor that measures it, the expected value, the tolerance and why;
# `lost: true` where the source's figure is lost.
rows:
- id: hydrofoil.linear.C1
  statement: Linear pitch-heave coefficient C1 (theta pitch-rate damping) = 10.791 1/s
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 (L1150-1169)
  measure:
    extractor: hydrofoil_linear_coefficient
    args:
      name: C1
    unit: 1/s
  expected: 10.791 1/s
  tolerance:
    rel: 0.02
  reason: 'finite differences of the nonlinear model about the listing''s trim (11.5 ft, level,
    zero flaps); the thesis''s linearisation drops products and resolves with small angles,
    the plant keeps them: 2 %'
- id: hydrofoil.linear.C2
  statement: Linear pitch-heave coefficient C2 (pitch acceleration per heave velocity) = 0.063
    rad/(ft s)
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 (L1150-1169)
  measure:
    extractor: hydrofoil_linear_coefficient
    args:
      name: C2
    unit: rad/(ft s)
  expected: 0.063 rad/(ft s)
  tolerance:
    rel: 0.02
  reason: 'finite differences of the nonlinear model about the listing''s trim (11.5 ft, level,
    zero flaps); the thesis''s linearisation drops products and resolves with small angles,
    the plant keeps them: 2 %'
- id: hydrofoil.linear.C3
  statement: Linear pitch-heave coefficient C3 (pitch acceleration per forward flap degree)
    = 0.083 rad/s^2/deg
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 (L1150-1169)
  measure:
    extractor: hydrofoil_linear_coefficient
    args:
      name: C3
    unit: rad/s^2/deg
  expected: 0.083 rad/s^2/deg
  tolerance:
    rel: 0.02
  reason: 'finite differences of the nonlinear model about the listing''s trim (11.5 ft, level,
    zero flaps); the thesis''s linearisation drops products and resolves with small angles,
    the plant keeps them: 2 %'
- id: hydrofoil.linear.C4
  statement: Linear pitch-heave coefficient C4 (pitch acceleration per aft flap degree (minus))
    = 0.0394 rad/s^2/deg
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 (L1150-1169)
  measure:
    extractor: hydrofoil_linear_coefficient
    args:
      name: C4
    unit: rad/s^2/deg
  expected: 0.0394 rad/s^2/deg
  tolerance:
    rel: 0.02
  reason: 'finite differences of the nonlinear model about the listing''s trim (11.5 ft, level,
    zero flaps); the thesis''s linearisation drops products and resolves with small angles,
    the plant keeps them: 2 %'
- id: hydrofoil.linear.C5
  statement: Linear pitch-heave coefficient C5 (heave damping) = 7.61 1/s
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 (L1150-1169)
  measure:
    extractor: hydrofoil_linear_coefficient
    args:
      name: C5
    unit: 1/s
  expected: 7.61 1/s
  tolerance:
    rel: 0.02
  reason: 'finite differences of the nonlinear model about the listing''s trim (11.5 ft, level,
    zero flaps); the thesis''s linearisation drops products and resolves with small angles,
    the plant keeps them: 2 %'
- id: hydrofoil.linear.C6
  statement: Linear pitch-heave coefficient C6 (heave acceleration per pitch rate) = 76.33
    ft/s/rad
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 (L1150-1169)
  measure:
    extractor: hydrofoil_linear_coefficient
    args:
      name: C6
    unit: ft/s/rad
  expected: 76.33 ft/s/rad
  tolerance:
    rel: 0.02
  reason: 'finite differences of the nonlinear model about the listing''s trim (11.5 ft, level,
    zero flaps); the thesis''s linearisation drops products and resolves with small angles,
    the plant keeps them: 2 %'
- id: hydrofoil.linear.C7
  statement: Linear pitch-heave coefficient C7 (heave acceleration per pitch angle) = 32.2
    ft/s^2/rad
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 (L1150-1169)
  measure:
    extractor: hydrofoil_linear_coefficient
    args:
      name: C7
    unit: ft/s^2/rad
  expected: 32.2 ft/s^2/rad
  tolerance:
    rel: 0.02
  reason: 'finite differences of the nonlinear model about the listing''s trim (11.5 ft, level,
    zero flaps); the thesis''s linearisation drops products and resolves with small angles,
    the plant keeps them: 2 %; the listing has no term that gives C7 (numerically g), so this
    row is expected to fail: docs/hydrofoil.md#known-limits'
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.linear.C7_listing
    evidence: 'the thesis''s linear heave equation carries -32.2 theta (numerically g),
      which its own listing does not have: neither the closed forms of its coefficients
      (L1115-1147) nor the listing''s equations give a pitch-angle term'
- id: hydrofoil.linear.C7_listing
  statement: 'The listing''s heave equation, linearised about its trim, has no term in
    the pitch angle: C7 = 0 ft/s^2/rad (the gravity component along the body z axis changes
    as cos theta, the foils'' angle of attack with w, not theta)'
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis listing (DSL), eqs. 3-9, 3-10
  measure:
    extractor: hydrofoil_linear_coefficient
    args:
      name: C7
    unit: ft/s^2/rad
  expected: 0 ft/s^2/rad
  tolerance:
    abs: 0.644 ft/s^2/rad
  reason: finite differences of the nonlinear model about the listing's trim, as the other
    coefficients; 2 % of the thesis's 32.2
- id: hydrofoil.linear.C8
  statement: Linear pitch-heave coefficient C8 (heave acceleration per forward flap degree
    (minus)) = 1.04 ft/s^2/deg
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 (L1150-1169)
  measure:
    extractor: hydrofoil_linear_coefficient
    args:
      name: C8
    unit: ft/s^2/deg
  expected: 1.04 ft/s^2/deg
  tolerance:
    rel: 0.02
  reason: 'finite differences of the nonlinear model about the listing''s trim (11.5 ft, level,
    zero flaps); the thesis''s linearisation drops products and resolves with small angles,
    the plant keeps them: 2 %'
- id: hydrofoil.linear.C9
  statement: Linear pitch-heave coefficient C9 (heave acceleration per aft flap degree (minus))
    = 1.215 ft/s^2/deg
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 (L1150-1169)
  measure:
    extractor: hydrofoil_linear_coefficient
    args:
      name: C9
    unit: ft/s^2/deg
  expected: 1.215 ft/s^2/deg
  tolerance:
    rel: 0.02
  reason: 'finite differences of the nonlinear model about the listing''s trim (11.5 ft, level,
    zero flaps); the thesis''s linearisation drops products and resolves with small angles,
    the plant keeps them: 2 %'
- id: hydrofoil.open_loop.pole_0p0261
  statement: 'Open-loop pitch-heave characteristic equation s(s - 0.0261)(s + 6.55)(s + 11.876):
    the right-half-plane pole'
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis L1157-1244
  measure:
    extractor: hydrofoil_open_loop_pole
    args:
      near: 0.0261
    unit: 1/s
  expected: 0.0261 1/s
  tolerance:
    abs: 0.005
  reason: 'eigenvalue of the linearised model (states Z = integral of w, w, theta, q as the
    thesis) nearest the thesis''s pole; 0.005 /s: the unstable pole comes from the C7 term
    the listing lacks, so this row is expected to fail'
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.open_loop.pole_0_listing
    evidence: 'the pole comes from the C7 = 32.2 term: the thesis''s characteristic equation
      is s (s^3 + 18.4 s^2 + 77.31 s - 2.03) with it, its listing''s linearisation s^2
      (s + 6.50)(s + 11.97) without it'
- id: hydrofoil.open_loop.pole_0_listing
  statement: 'The listing''s linearisation (C7 = 0): open-loop poles 0, 0, -6.50, -11.97,
    no right-half-plane pole'
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis listing (DSL), linearised as eqs. 3-9 to 3-24
  measure:
    extractor: hydrofoil_open_loop_pole
    args:
      near: 0.0
    unit: 1/s
  expected: 0 1/s
  tolerance:
    abs: 0.005
  reason: eigenvalue of the linearised model (states Z, w, theta, q as the thesis) nearest
    0; 0.005 /s as the thesis's pole row
- id: hydrofoil.open_loop.pole_m6p55
  statement: 'Open-loop pitch-heave characteristic equation s(s - 0.0261)(s + 6.55)(s + 11.876):
    the pole at -6.55'
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis L1157-1244
  measure:
    extractor: hydrofoil_open_loop_pole
    args:
      near: -6.55
    unit: 1/s
  expected: -6.55 1/s
  tolerance:
    rel: 0.02
  reason: 'eigenvalue of the linearised model (states Z = integral of w, w, theta, q as the
    thesis) nearest the thesis''s pole; the thesis''s linearisation drops products and resolves
    with small angles, the plant keeps them: 2 %'
- id: hydrofoil.open_loop.pole_m11p876
  statement: 'Open-loop pitch-heave characteristic equation s(s - 0.0261)(s + 6.55)(s + 11.876):
    the pole at -11.876'
  source:
    docs: docs/hydrofoil.md#known-limits
    section: Nagara 1974 thesis L1157-1244
  measure:
    extractor: hydrofoil_open_loop_pole
    args:
      near: -11.876
    unit: 1/s
  expected: -11.876 1/s
  tolerance:
    rel: 0.02
  reason: 'eigenvalue of the linearised model (states Z = integral of w, w, theta, q as the
    thesis) nearest the thesis''s pole; the thesis''s linearisation drops products and resolves
    with small angles, the plant keeps them: 2 %'
- id: hydrofoil.design.forward_only.natural_frequency
  statement: 'Forward foil only, K = 5 deg/ft: the height-loop roots become repeated real
    roots at -1.6 (natural frequency)'
  source:
    docs: docs/hydrofoil.md#foil-height-control
    section: Nagara 1974 thesis L1245-1325
  measure:
    extractor: hydrofoil_design_roots
    args:
      loop: forward_only
      quantity: natural_frequency
    unit: rad/s
  expected: 1.6 rad/s
  tolerance:
    rel: 0.15
  reason: closed loop of the linearised plant with the thesis's gains; the thesis read its
    roots off hand-drawn loci (several do not follow from its own transfer functions), so
    15 %
- id: hydrofoil.design.forward_only.damping
  statement: 'Forward foil only, K = 5 deg/ft: the height-loop roots become repeated real
    roots at -1.6 (damping)'
  source:
    docs: docs/hydrofoil.md#foil-height-control
    section: Nagara 1974 thesis L1245-1325
  measure:
    extractor: hydrofoil_design_roots
    args:
      loop: forward_only
      quantity: damping
    unit: '1'
  expected: 1.0 1
  tolerance:
    rel: 0.15
  reason: closed loop of the linearised plant with the thesis's gains; the thesis read its
    roots off hand-drawn loci (several do not follow from its own transfer functions), so
    15 %
- id: hydrofoil.design.aft_only.natural_frequency
  statement: 'Aft foil only, K = -47 deg/ft: height-loop roots at -3 +- j3 (natural frequency)'
  source:
    docs: docs/hydrofoil.md#foil-height-control
    section: Nagara 1974 thesis L1329-1352
  measure:
    extractor: hydrofoil_design_roots
    args:
      loop: aft_only
      quantity: natural_frequency
    unit: rad/s
  expected: 4.243 rad/s
  tolerance:
    rel: 0.15
  reason: closed loop of the linearised plant with the thesis's gains; the thesis read its
    roots off hand-drawn loci (several do not follow from its own transfer functions), so
    15 %
- id: hydrofoil.design.aft_only.damping
  statement: 'Aft foil only, K = -47 deg/ft: height-loop roots at -3 +- j3 (damping)'
  source:
    docs: docs/hydrofoil.md#foil-height-control
    section: Nagara 1974 thesis L1329-1352
  measure:
    extractor: hydrofoil_design_roots
    args:
      loop: aft_only
      quantity: damping
    unit: '1'
  expected: 0.707 1
  tolerance:
    rel: 0.15
  reason: closed loop of the linearised plant with the thesis's gains; the thesis read its
    roots off hand-drawn loci (several do not follow from its own transfer functions), so
    15 %
- id: hydrofoil.design.mimo.natural_frequency
  statement: 'Multivariable design K1 = 5 deg/ft, K2 = -98 deg/rad: dominant roots at -0.7
    +- j0.2 (natural frequency)'
  source:
    docs: docs/hydrofoil.md#foil-height-control
    section: Nagara 1974 thesis L1632-1644
  measure:
    extractor: hydrofoil_design_roots
    args:
      loop: mimo
      quantity: natural_frequency
    unit: rad/s
  expected: 0.728 rad/s
  tolerance:
    rel: 0.15
  reason: closed loop of the linearised plant with the thesis's gains; the thesis read its
    roots off hand-drawn loci (several do not follow from its own transfer functions), so
    15 %
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.design.mimo.natural_frequency_tf
    evidence: 'the thesis''s own transfer-function matrix closed with K1 = 5 deg/ft and
      K2 = -98 deg/rad has the roots -1.97, -2.31, -6.54, -7.58 (python -m vessel_sim.validation.sources):
      a dominant pair of 2.14 rad/s, not -0.7 +- j0.2, which the thesis read off a hand-drawn
      locus'
- id: hydrofoil.design.mimo.damping
  statement: 'Multivariable design K1 = 5 deg/ft, K2 = -98 deg/rad: dominant roots at -0.7
    +- j0.2 (damping)'
  source:
    docs: docs/hydrofoil.md#foil-height-control
    section: Nagara 1974 thesis L1632-1644
  measure:
    extractor: hydrofoil_design_roots
    args:
      loop: mimo
      quantity: damping
    unit: '1'
  expected: 0.962 1
  tolerance:
    rel: 0.15
  reason: closed loop of the linearised plant with the thesis's gains; the thesis read its
    roots off hand-drawn loci (several do not follow from its own transfer functions), so
    15 %
- id: hydrofoil.design.mimo.natural_frequency_tf
  statement: 'Multivariable design K1 = 5 deg/ft, K2 = -98 deg/rad, by the thesis''s own
    transfer-function matrix: roots -1.97, -2.31, -6.54, -7.58, the dominant pair''s natural
    frequency 2.14 rad/s'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis L1157-1244, L1632-1644; computed by vessel_sim/validation/sources.py
  measure:
    extractor: hydrofoil_design_roots
    args:
      loop: mimo
      quantity: natural_frequency
    unit: rad/s
  expected: 2.14 rad/s
  tolerance:
    rel: 0.05
  reason: 'closed loop of the linearised plant with the thesis''s gains against that of
    the thesis''s own equations; they differ by the -32.2 theta term and the coefficients
    (within 2 %): 5 %'
- id: hydrofoil.design.roll.natural_frequency
  statement: 'Roll loop, lead network (zero -1.5, pole -15), K3 = -82 deg/rad: roots at -3.5
    +- j0.75 (zeta 0.96, wn 3.6) (natural frequency)'
  source:
    docs: docs/hydrofoil.md#foil-height-control
    section: Nagara 1974 thesis L1748-1784
  measure:
    extractor: hydrofoil_design_roots
    args:
      loop: roll
      quantity: natural_frequency
    unit: rad/s
  expected: 3.6 rad/s
  tolerance:
    rel: 0.15
  reason: closed loop of the linearised plant with the thesis's gains; the thesis read its
    roots off hand-drawn loci (several do not follow from its own transfer functions), so
    15 %
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.design.roll.slowest_root_tf
    evidence: the thesis's own roll equation phi/dS = -0.1/s^2 with the listing's lead
      network and K3 = -82 deg/rad has the roots -2.35, -6.32 +- j3.51 (s^3 + 15.0 s^2
      + 82.0 s + 122.9; python -m vessel_sim.validation.sources), not -3.5 +- j0.75, which
      the thesis read off a hand-drawn locus (a gain of about 69 would give them)
- id: hydrofoil.design.roll.damping
  statement: 'Roll loop, lead network (zero -1.5, pole -15), K3 = -82 deg/rad: roots at -3.5
    +- j0.75 (zeta 0.96, wn 3.6) (damping)'
  source:
    docs: docs/hydrofoil.md#foil-height-control
    section: Nagara 1974 thesis L1748-1784
  measure:
    extractor: hydrofoil_design_roots
    args:
      loop: roll
      quantity: damping
    unit: '1'
  expected: 0.96 1
  tolerance:
    rel: 0.15
  reason: closed loop of the linearised plant with the thesis's gains; the thesis read its
    roots off hand-drawn loci (several do not follow from its own transfer functions), so
    15 %
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.design.roll.slowest_root_tf
    evidence: the thesis's own roll equation phi/dS = -0.1/s^2 with the listing's lead
      network and K3 = -82 deg/rad has the roots -2.35, -6.32 +- j3.51 (s^3 + 15.0 s^2
      + 82.0 s + 122.9; python -m vessel_sim.validation.sources), not -3.5 +- j0.75, which
      the thesis read off a hand-drawn locus (a gain of about 69 would give them)
- id: hydrofoil.design.roll.slowest_root_tf
  statement: 'Roll loop by the thesis''s own roll equation phi/dS = -0.1/s^2, the listing''s
    lead network (1 + 0.667 s)/(1 + 0.0667 s) and K3 = -82 deg/rad: roots -2.35, -6.32
    +- j3.51, the slowest at -2.35 1/s'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis eq. 4-20, the listing's lead network and gain (L1748-1784,
      L2071, L2127); computed by vessel_sim/validation/sources.py
  measure:
    extractor: hydrofoil_design_slowest_root
    args:
      loop: roll
    unit: 1/s
  expected: -2.35 1/s
  tolerance:
    rel: 0.15
  reason: the slowest root of the linearised plant's roll loop with the thesis's gain,
    against that of the thesis's own roll equation; 15 % as the design rows
  cause:
    kind: model-departure
    docs: docs/hydrofoil.md#known-limits
    evidence: 'the plant is the listing: each panel''s angle of attack carries the roll
      rate (p y_i) and so does each strut''s sideslip, a roll damping dp''/dp = -8.1 1/s
      about the trim that the thesis''s roll equation phi/dS = -0.1/s^2 leaves out; with
      that damping alone its own loop takes 3.18 s to recover (python -m vessel_sim.validation.sources),
      and the plant''s roll loop has its slowest root at -0.65 1/s; the strut side force
      also couples roll to sideslip and yaw'
- id: hydrofoil.s1.rise_time
  statement: 'height step 9.5 to 11.5 ft (sensor height): follows the best second-order approximation,
    poles -1.25, -2.2 (wn 1.658, zeta 1.04): 10-90 % rise time 2.146 s'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s1_height_step_up
  measure:
    key: sensor_height_rise_time
    unit: s
  expected: 2.146 s
  tolerance:
    rel: 0.25
  reason: 'the responses "followed closely the response of the best second order approximation";
    no figures survive, and the thesis''s design roots are readings off hand plots: 25 % on
    the rise time'
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.s1.rise_time_tf
    evidence: the thesis's own equations, closed as its listing closes them with the +-5
      deg flap limit, give 0.557 s and 10.6 % overshoot (0.45 s and 11 % without the flap
      limit) (python -m vessel_sim.validation.sources), not the second-order approximation's
      2.15 s without overshoot
- id: hydrofoil.s1.overshoot
  statement: 'height step 9.5 to 11.5 ft (sensor height): follows the best second-order approximation,
    poles -1.25, -2.2 (wn 1.658, zeta 1.04): no overshoot'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s1_height_step_up
  measure:
    key: sensor_height_overshoot_pct
    unit: '%'
  expected: 0 %
  tolerance:
    abs: 5 %
  reason: overshoot of the second-order reference; 5 percentage points for "closely"
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.s1.overshoot_tf
    evidence: the thesis's own equations, closed as its listing closes them with the +-5
      deg flap limit, give 0.557 s and 10.6 % overshoot (0.45 s and 11 % without the flap
      limit) (python -m vessel_sim.validation.sources), not the second-order approximation's
      2.15 s without overshoot
- id: hydrofoil.s1.rise_time_tf
  statement: 'height step 9.5 to 11.5 ft (sensor height), by the thesis''s own equations
    (its pitch-heave equations and sensor height closed with the listing''s gains, 5 deg/ft
    and -98 deg/rad, flaps limited to +-5 deg): 10-90 % rise time 0.557 s'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 with its coefficients (L1150-1169), the
      sensor height (L1193-1221), the listing's gains and flap limit (L2071, L2127); computed
      by vessel_sim/validation/sources.py
  scenario: hydrofoil_s1_height_step_up
  measure:
    key: sensor_height_rise_time
    unit: s
  expected: 0.557 s
  tolerance:
    rel: 0.1
  reason: 'the figure of the thesis''s own equations, not of a plot; they differ from
    the plant by the -32.2 theta term its listing lacks, the linearisation (the coefficients
    within 2 %) and the listing''s discrete controller at 40 Hz: 10 %'
- id: hydrofoil.s1.overshoot_tf
  statement: 'height step 9.5 to 11.5 ft (sensor height), by the thesis''s own equations
    (its pitch-heave equations and sensor height closed with the listing''s gains, 5 deg/ft
    and -98 deg/rad, flaps limited to +-5 deg): overshoot 10.6 %'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 with its coefficients (L1150-1169), the
      sensor height (L1193-1221), the listing's gains and flap limit (L2071, L2127); computed
      by vessel_sim/validation/sources.py
  scenario: hydrofoil_s1_height_step_up
  measure:
    key: sensor_height_overshoot_pct
    unit: '%'
  expected: 10.6 %
  tolerance:
    abs: 5 %
  reason: the figure of the thesis's own equations; 5 percentage points, as the statement's
    own rows
- id: hydrofoil.s2.rise_time
  statement: 'height step 11.5 to 9.5 ft (sensor height): follows the best second-order approximation,
    poles -1.25, -2.2 (wn 1.658, zeta 1.04): 10-90 % rise time 2.146 s'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s2_height_step_down
  measure:
    key: sensor_height_rise_time
    unit: s
  expected: 2.146 s
  tolerance:
    rel: 0.25
  reason: 'the responses "followed closely the response of the best second order approximation";
    no figures survive, and the thesis''s design roots are readings off hand plots: 25 % on
    the rise time'
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.s2.rise_time_tf
    evidence: the thesis's own equations, closed as its listing closes them with the +-5
      deg flap limit, give 0.557 s and 10.6 % overshoot (0.45 s and 11 % without the flap
      limit) (python -m vessel_sim.validation.sources), not the second-order approximation's
      2.15 s without overshoot
- id: hydrofoil.s2.overshoot
  statement: 'height step 11.5 to 9.5 ft (sensor height): follows the best second-order approximation,
    poles -1.25, -2.2 (wn 1.658, zeta 1.04): no overshoot'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s2_height_step_down
  measure:
    key: sensor_height_overshoot_pct
    unit: '%'
  expected: 0 %
  tolerance:
    abs: 5 %
  reason: overshoot of the second-order reference; 5 percentage points for "closely"
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.s2.overshoot_tf
    evidence: the thesis's own equations, closed as its listing closes them with the +-5
      deg flap limit, give 0.557 s and 10.6 % overshoot (0.45 s and 11 % without the flap
      limit) (python -m vessel_sim.validation.sources), not the second-order approximation's
      2.15 s without overshoot
- id: hydrofoil.s2.rise_time_tf
  statement: 'height step 11.5 to 9.5 ft (sensor height), by the thesis''s own equations
    (its pitch-heave equations and sensor height closed with the listing''s gains, 5 deg/ft
    and -98 deg/rad, flaps limited to +-5 deg): 10-90 % rise time 0.557 s'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 with its coefficients (L1150-1169), the
      sensor height (L1193-1221), the listing's gains and flap limit (L2071, L2127); computed
      by vessel_sim/validation/sources.py
  scenario: hydrofoil_s2_height_step_down
  measure:
    key: sensor_height_rise_time
    unit: s
  expected: 0.557 s
  tolerance:
    rel: 0.1
  reason: 'the figure of the thesis''s own equations, not of a plot; they differ from
    the plant by the -32.2 theta term its listing lacks, the linearisation (the coefficients
    within 2 %) and the listing''s discrete controller at 40 Hz: 10 %'
- id: hydrofoil.s2.overshoot_tf
  statement: 'height step 11.5 to 9.5 ft (sensor height), by the thesis''s own equations
    (its pitch-heave equations and sensor height closed with the listing''s gains, 5 deg/ft
    and -98 deg/rad, flaps limited to +-5 deg): overshoot 10.6 %'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 with its coefficients (L1150-1169), the
      sensor height (L1193-1221), the listing's gains and flap limit (L2071, L2127); computed
      by vessel_sim/validation/sources.py
  scenario: hydrofoil_s2_height_step_down
  measure:
    key: sensor_height_overshoot_pct
    unit: '%'
  expected: 10.6 %
  tolerance:
    abs: 5 %
  reason: the figure of the thesis's own equations; 5 percentage points, as the statement's
    own rows
- id: hydrofoil.s3.rise_time
  statement: 'recovery from 2 deg bow up: follows the best second-order approximation, 3.99/(s^2
    + 4 s + 3.99) of the listing: 10-90 % rise time 1.684 s'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s3_pitch_bow_up
  measure:
    key: pitch_rise_time
    unit: s
  expected: 1.684 s
  tolerance:
    rel: 0.25
  reason: 'the responses "followed closely the response of the best second order approximation";
    no figures survive, and the thesis''s design roots are readings off hand plots: 25 % on
    the rise time'
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.s3.rise_time_tf
    evidence: the thesis's own equations, closed as its listing closes them with the +-5
      deg flap limit, give 0.629 s and 26.2 % overshoot (python -m vessel_sim.validation.sources),
      not 3.99/(s^2 + 4 s + 3.99)'s 1.68 s without overshoot
- id: hydrofoil.s3.overshoot
  statement: 'recovery from 2 deg bow up: follows the best second-order approximation, 3.99/(s^2
    + 4 s + 3.99) of the listing: no overshoot'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s3_pitch_bow_up
  measure:
    key: pitch_overshoot_pct
    unit: '%'
  expected: 0 %
  tolerance:
    abs: 5 %
  reason: overshoot of the second-order reference; 5 percentage points for "closely"
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.s3.overshoot_tf
    evidence: the thesis's own equations, closed as its listing closes them with the +-5
      deg flap limit, give 0.629 s and 26.2 % overshoot (python -m vessel_sim.validation.sources),
      not 3.99/(s^2 + 4 s + 3.99)'s 1.68 s without overshoot
- id: hydrofoil.s3.rise_time_tf
  statement: 'recovery from 2 deg bow up (pitch), by the thesis''s own equations (its
    pitch-heave equations and sensor height closed with the listing''s gains, 5 deg/ft
    and -98 deg/rad, flaps limited to +-5 deg): 10-90 % rise time 0.629 s'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 with its coefficients (L1150-1169), the
      sensor height (L1193-1221), the listing's gains and flap limit (L2071, L2127); computed
      by vessel_sim/validation/sources.py
  scenario: hydrofoil_s3_pitch_bow_up
  measure:
    key: pitch_rise_time
    unit: s
  expected: 0.629 s
  tolerance:
    rel: 0.1
  reason: 'the figure of the thesis''s own equations, not of a plot; they differ from
    the plant by the -32.2 theta term its listing lacks, the linearisation (the coefficients
    within 2 %) and the listing''s discrete controller at 40 Hz: 10 %'
- id: hydrofoil.s3.overshoot_tf
  statement: 'recovery from 2 deg bow up (pitch), by the thesis''s own equations (its
    pitch-heave equations and sensor height closed with the listing''s gains, 5 deg/ft
    and -98 deg/rad, flaps limited to +-5 deg): overshoot 26.2 %'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 with its coefficients (L1150-1169), the
      sensor height (L1193-1221), the listing's gains and flap limit (L2071, L2127); computed
      by vessel_sim/validation/sources.py
  scenario: hydrofoil_s3_pitch_bow_up
  measure:
    key: pitch_overshoot_pct
    unit: '%'
  expected: 26.2 %
  tolerance:
    abs: 5 %
  reason: the figure of the thesis's own equations; 5 percentage points, as the statement's
    own rows
- id: hydrofoil.s4.rise_time
  statement: 'recovery from 2 deg stern up: follows the best second-order approximation, 3.99/(s^2
    + 4 s + 3.99) of the listing: 10-90 % rise time 1.684 s'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s4_pitch_stern_up
  measure:
    key: pitch_rise_time
    unit: s
  expected: 1.684 s
  tolerance:
    rel: 0.25
  reason: 'the responses "followed closely the response of the best second order approximation";
    no figures survive, and the thesis''s design roots are readings off hand plots: 25 % on
    the rise time'
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.s4.rise_time_tf
    evidence: the thesis's own equations, closed as its listing closes them with the +-5
      deg flap limit, give 0.629 s and 26.2 % overshoot (python -m vessel_sim.validation.sources),
      not 3.99/(s^2 + 4 s + 3.99)'s 1.68 s without overshoot
- id: hydrofoil.s4.overshoot
  statement: 'recovery from 2 deg stern up: follows the best second-order approximation, 3.99/(s^2
    + 4 s + 3.99) of the listing: no overshoot'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s4_pitch_stern_up
  measure:
    key: pitch_overshoot_pct
    unit: '%'
  expected: 0 %
  tolerance:
    abs: 5 %
  reason: overshoot of the second-order reference; 5 percentage points for "closely"
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.s4.overshoot_tf
    evidence: the thesis's own equations, closed as its listing closes them with the +-5
      deg flap limit, give 0.629 s and 26.2 % overshoot (python -m vessel_sim.validation.sources),
      not 3.99/(s^2 + 4 s + 3.99)'s 1.68 s without overshoot
- id: hydrofoil.s4.rise_time_tf
  statement: 'recovery from 2 deg stern up (pitch), by the thesis''s own equations (its
    pitch-heave equations and sensor height closed with the listing''s gains, 5 deg/ft
    and -98 deg/rad, flaps limited to +-5 deg): 10-90 % rise time 0.629 s'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 with its coefficients (L1150-1169), the
      sensor height (L1193-1221), the listing's gains and flap limit (L2071, L2127); computed
      by vessel_sim/validation/sources.py
  scenario: hydrofoil_s4_pitch_stern_up
  measure:
    key: pitch_rise_time
    unit: s
  expected: 0.629 s
  tolerance:
    rel: 0.1
  reason: 'the figure of the thesis''s own equations, not of a plot; they differ from
    the plant by the -32.2 theta term its listing lacks, the linearisation (the coefficients
    within 2 %) and the listing''s discrete controller at 40 Hz: 10 %'
- id: hydrofoil.s4.overshoot_tf
  statement: 'recovery from 2 deg stern up (pitch), by the thesis''s own equations (its
    pitch-heave equations and sensor height closed with the listing''s gains, 5 deg/ft
    and -98 deg/rad, flaps limited to +-5 deg): overshoot 26.2 %'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 with its coefficients (L1150-1169), the
      sensor height (L1193-1221), the listing's gains and flap limit (L2071, L2127); computed
      by vessel_sim/validation/sources.py
  scenario: hydrofoil_s4_pitch_stern_up
  measure:
    key: pitch_overshoot_pct
    unit: '%'
  expected: 26.2 %
  tolerance:
    abs: 5 %
  reason: the figure of the thesis's own equations; 5 percentage points, as the statement's
    own rows
- id: hydrofoil.s5.rise_time
  statement: 'roll recovery from 2 deg: follows the best second-order approximation, roots
    -3.5 +- j0.75: 10-90 % rise time 0.908 s'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s5_roll_port_up
  measure:
    key: roll_rise_time
    unit: s
  expected: 0.908 s
  tolerance:
    rel: 0.25
  reason: 'the responses "followed closely the response of the best second order approximation";
    no figures survive, and the thesis''s design roots are readings off hand plots: 25 % on
    the rise time'
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.s5.rise_time_tf
    evidence: the thesis's own roll equation, closed as its listing closes it with the
      +-5 deg flap limit, gives 0.59 s without overshoot (python -m vessel_sim.validation.sources),
      not the 0.91 s of the roots -3.5 +- j0.75, which its own loop does not have (-2.35,
      -6.32 +- j3.51)
- id: hydrofoil.s5.overshoot
  statement: 'roll recovery from 2 deg: follows the best second-order approximation, roots
    -3.5 +- j0.75: no overshoot'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s5_roll_port_up
  measure:
    key: roll_overshoot_pct
    unit: '%'
  expected: 0 %
  tolerance:
    abs: 5 %
  reason: overshoot of the second-order reference; 5 percentage points for "closely"
- id: hydrofoil.s5.rise_time_tf
  statement: 'roll recovery from 2 deg, by the thesis''s own equations (its roll equation
    phi/dS = -0.1/s^2 closed with K3 = -82 deg/rad through the listing''s lead network,
    flaps limited to +-5 deg): 10-90 % rise time 0.59 s'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis eq. 4-20, the listing's lead network and gain (L1748-1784,
      L2071, L2127); computed by vessel_sim/validation/sources.py
  scenario: hydrofoil_s5_roll_port_up
  measure:
    key: roll_rise_time
    unit: s
  expected: 0.59 s
  tolerance:
    rel: 0.1
  reason: 'the figure of the thesis''s own equations, not of a plot; they differ from
    the plant by the -32.2 theta term its listing lacks, the linearisation (the coefficients
    within 2 %) and the listing''s discrete controller at 40 Hz: 10 %'
  cause:
    kind: model-departure
    docs: docs/hydrofoil.md#known-limits
    evidence: 'the plant is the listing: each panel''s angle of attack carries the roll
      rate (p y_i) and so does each strut''s sideslip, a roll damping dp''/dp = -8.1 1/s
      about the trim that the thesis''s roll equation phi/dS = -0.1/s^2 leaves out; with
      that damping alone its own loop takes 3.18 s to recover (python -m vessel_sim.validation.sources),
      and the plant''s roll loop has its slowest root at -0.65 1/s; the strut side force
      also couples roll to sideslip and yaw'
- id: hydrofoil.s6.rise_time
  statement: 'roll recovery from -2 deg: follows the best second-order approximation, roots
    -3.5 +- j0.75: 10-90 % rise time 0.908 s'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s6_roll_starboard_up
  measure:
    key: roll_rise_time
    unit: s
  expected: 0.908 s
  tolerance:
    rel: 0.25
  reason: 'the responses "followed closely the response of the best second order approximation";
    no figures survive, and the thesis''s design roots are readings off hand plots: 25 % on
    the rise time'
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.s6.rise_time_tf
    evidence: the thesis's own roll equation, closed as its listing closes it with the
      +-5 deg flap limit, gives 0.59 s without overshoot (python -m vessel_sim.validation.sources),
      not the 0.91 s of the roots -3.5 +- j0.75, which its own loop does not have (-2.35,
      -6.32 +- j3.51)
- id: hydrofoil.s6.overshoot
  statement: 'roll recovery from -2 deg: follows the best second-order approximation, roots
    -3.5 +- j0.75: no overshoot'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s6_roll_starboard_up
  measure:
    key: roll_overshoot_pct
    unit: '%'
  expected: 0 %
  tolerance:
    abs: 5 %
  reason: overshoot of the second-order reference; 5 percentage points for "closely"
- id: hydrofoil.s6.rise_time_tf
  statement: 'roll recovery from -2 deg, by the thesis''s own equations (its roll equation
    phi/dS = -0.1/s^2 closed with K3 = -82 deg/rad through the listing''s lead network,
    flaps limited to +-5 deg): 10-90 % rise time 0.59 s'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis eq. 4-20, the listing's lead network and gain (L1748-1784,
      L2071, L2127); computed by vessel_sim/validation/sources.py
  scenario: hydrofoil_s6_roll_starboard_up
  measure:
    key: roll_rise_time
    unit: s
  expected: 0.59 s
  tolerance:
    rel: 0.1
  reason: 'the figure of the thesis''s own equations, not of a plot; they differ from
    the plant by the -32.2 theta term its listing lacks, the linearisation (the coefficients
    within 2 %) and the listing''s discrete controller at 40 Hz: 10 %'
  cause:
    kind: model-departure
    docs: docs/hydrofoil.md#known-limits
    evidence: 'the plant is the listing: each panel''s angle of attack carries the roll
      rate (p y_i) and so does each strut''s sideslip, a roll damping dp''/dp = -8.1 1/s
      about the trim that the thesis''s roll equation phi/dS = -0.1/s^2 leaves out; with
      that damping alone its own loop takes 3.18 s to recover (python -m vessel_sim.validation.sources),
      and the plant''s roll loop has its slowest root at -0.65 1/s; the strut side force
      also couples roll to sideslip and yaw'
- id: hydrofoil.s7.rise_time
  statement: 'forward foil only, +2 ft: follows the best second-order approximation, repeated
    roots at -1.6: 10-90 % rise time 2.099 s'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s7_forward_only_2ft
  measure:
    key: sensor_height_rise_time
    unit: s
  expected: 2.099 s
  tolerance:
    rel: 0.25
  reason: 'the responses "followed closely the response of the best second order approximation";
    no figures survive, and the thesis''s design roots are readings off hand plots: 25 % on
    the rise time'
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.s7.rise_time_tf
    evidence: the thesis's own equations, closed as its listing closes them with the +-5
      deg flap limit, give 0.530 s and 17.5 % overshoot (python -m vessel_sim.validation.sources),
      not the repeated roots' 2.10 s without overshoot
- id: hydrofoil.s7.overshoot
  statement: 'forward foil only, +2 ft: follows the best second-order approximation, repeated
    roots at -1.6: no overshoot'
  source:
    docs: docs/hydrofoil.md#scenarios
    section: Nagara 1974 thesis L1691-1825, L1245-1325
  scenario: hydrofoil_s7_forward_only_2ft
  measure:
    key: sensor_height_overshoot_pct
    unit: '%'
  expected: 0 %
  tolerance:
    abs: 5 %
  reason: overshoot of the second-order reference; 5 percentage points for "closely"
  cause:
    kind: source-inconsistent
    sibling: hydrofoil.s7.overshoot_tf
    evidence: the thesis's own equations, closed as its listing closes them with the +-5
      deg flap limit, give 0.530 s and 17.5 % overshoot (python -m vessel_sim.validation.sources),
      not the repeated roots' 2.10 s without overshoot
- id: hydrofoil.s7.rise_time_tf
  statement: 'forward foil only, +2 ft (sensor height), by the thesis''s own equations
    (its pitch-heave equations and sensor height closed with the listing''s forward loop
    alone, 5 deg/ft, the aft flap fixed, flaps limited to +-5 deg): 10-90 % rise time
    0.53 s'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 with its coefficients (L1150-1169), the
      sensor height (L1193-1221), the listing's gains and flap limit (L2071, L2127); computed
      by vessel_sim/validation/sources.py
  scenario: hydrofoil_s7_forward_only_2ft
  measure:
    key: sensor_height_rise_time
    unit: s
  expected: 0.53 s
  tolerance:
    rel: 0.1
  reason: 'the figure of the thesis''s own equations, not of a plot; they differ from
    the plant by the -32.2 theta term its listing lacks, the linearisation (the coefficients
    within 2 %) and the listing''s discrete controller at 40 Hz: 10 %'
- id: hydrofoil.s7.overshoot_tf
  statement: 'forward foil only, +2 ft (sensor height), by the thesis''s own equations
    (its pitch-heave equations and sensor height closed with the listing''s forward loop
    alone, 5 deg/ft, the aft flap fixed, flaps limited to +-5 deg): overshoot 17.5 %'
  source:
    docs: docs/hydrofoil.md#the-thesiss-figures-against-its-own-transfer-functions
    section: Nagara 1974 thesis eqs. 3-9 to 3-24 with its coefficients (L1150-1169), the
      sensor height (L1193-1221), the listing's gains and flap limit (L2071, L2127); computed
      by vessel_sim/validation/sources.py
  scenario: hydrofoil_s7_forward_only_2ft
  measure:
    key: sensor_height_overshoot_pct
    unit: '%'
  expected: 17.5 %
  tolerance:
    abs: 5 %
  reason: the figure of the thesis's own equations; 5 percentage points, as the statement's
    own rows
- id: hydrofoil.s8.flap_limited
  statement: 'Aft foil only, K = -47 deg/ft, +2 ft: the flap angle is limited at +-5 deg'
  source:
    docs: docs/hydrofoil.md#single-foil-modes
    section: Nagara 1974 thesis L1360-1381, Figs 17, 18
  scenario: hydrofoil_s8_aft_only_2ft
  measure:
    key: time_at_flap_limit_aft_mid
    unit: s
  expected: null
  tolerance:
    min: 0.1 s
  reason: 'the ordered flap (47 deg/ft times the step) exceeds 5 deg: the flap must sit at
    its limit for a while (at least four 0.025 s steps)'
- id: hydrofoil.s8.response
  statement: 'Aft foil only, +2 ft: height response'
  source:
    docs: docs/hydrofoil.md#single-foil-modes
    section: Nagara 1974 thesis Fig. 17 (curve lost)
  scenario: hydrofoil_s8_aft_only_2ft
  measure:
    key: sensor_height_rise_time
    unit: s
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/hydrofoil.md#single-foil-modes
    evidence: 'Nagara 1974 thesis Fig. 17 (curve lost): the aft-foil-only height response;
      only its caption survives in the OCR'
- id: hydrofoil.s9.flap_limited
  statement: 'Aft foil only, K = -47 deg/ft, +0.5 ft: the flap angle is limited at +-5 deg'
  source:
    docs: docs/hydrofoil.md#single-foil-modes
    section: Nagara 1974 thesis L1360-1381, Figs 17, 18
  scenario: hydrofoil_s9_aft_only_0_5ft
  measure:
    key: time_at_flap_limit_aft_mid
    unit: s
  expected: null
  tolerance:
    min: 0.1 s
  reason: 'the ordered flap (47 deg/ft times the step) exceeds 5 deg: the flap must sit at
    its limit for a while (at least four 0.025 s steps)'
- id: hydrofoil.s9.response
  statement: 'Aft foil only, +0.5 ft: height response'
  source:
    docs: docs/hydrofoil.md#single-foil-modes
    section: Nagara 1974 thesis Fig. 18 (curve lost)
  scenario: hydrofoil_s9_aft_only_0_5ft
  measure:
    key: sensor_height_rise_time
    unit: s
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/hydrofoil.md#single-foil-modes
    evidence: 'Nagara 1974 thesis Fig. 18 (curve lost): the aft-foil-only height response;
      only its caption survives in the OCR'
