# Validation statements: container ship (TNO "Abel Tasman" report).
# Fixed before anything was measured (scripts/validate; schema in validation/README.md).
# Each row: one quantitative statement of the source as the project's documents give it, the
# run or library extractor that measures it, the expected value, the tolerance and why;
# `lost: true` where the source's figure is lost.
rows:
- id: ship.design_point.rpm_22kn
  statement: 'Design point: 110 RPM at the 22 kn straight run (32,450 DHP at 110 RPM)'
  source:
    docs: docs/ship.md#propeller
    section: TNO report section 3.1, principal data
  measure:
    extractor: ship_design_point
    args:
      speed: 22 kn
      quantity: rpm
    unit: rpm
  expected: 110 rpm
  tolerance:
    rel: 0.05
  reason: 'the propeller curves are stand-ins (B-series regression at P/D 1.0, A_E/A_0 0.75,
    the report''s own B5-75 curves being lost) and the resistance is "corrected for trial
    condition": 5 %'
- id: ship.design_point.dhp_22kn
  statement: Design absorbed power 32,450 DHP at 110 RPM (the 22 kn straight run)
  source:
    docs: docs/ship.md#propeller
    section: TNO report section 3.1, principal data
  measure:
    extractor: ship_design_point
    args:
      speed: 22 kn
      quantity: power
    unit: HP
  expected: 32450 HP
  tolerance:
    rel: 0.05
  reason: 'as the RPM: stand-in propeller curves and the trial-condition resistance, 5 %'
- id: ship.engine.max_power_ahead
  statement: 'Maximum ahead power at the turbine: 33,748 HP at 110 RPM (32,450 HP at the propeller
    plus 4 % shaft losses), from Q_T,max,ahead = 2,137,403 N m'
  source:
    docs: docs/ship.md#steam-turbine-and-shaft
    section: TNO report section 3.5
  measure:
    extractor: ship_turbine_power
    args:
      steam: 1.0
      speed: 110 rpm
    unit: HP
  expected: 33748 HP
  tolerance:
    rel: 0.01
  reason: 'turbine torque at full steam and 110 RPM times the shaft speed; 1 %: the printed
    torque and power of the report differ by 0.8 % between themselves'
- id: ship.engine.max_power_astern
  statement: 'Maximum astern power at the propeller shaft: 15,800 HP at 66 RPM (Q_T,max,astern
    = 1,711,690 N m includes the friction at 66 RPM)'
  source:
    docs: docs/ship.md#steam-turbine-and-shaft
    section: TNO report section 3.5
  measure:
    extractor: ship_turbine_power
    args:
      steam: -1.0
      speed: -66 rpm
      less_friction: true
    unit: HP
  expected: 15800 HP
  tolerance:
    rel: 0.01
  reason: 'turbine torque at full astern steam and 66 RPM astern, less the shaft friction,
    times the shaft speed (metric HP); 1 %: the report gives the power to three figures'
- id: ship.engine.friction_share
  statement: Shaft friction Q_F,max = 4 % of the maximum propeller torque (at 110 RPM)
  source:
    docs: docs/ship.md#steam-turbine-and-shaft
    section: TNO report section 2.8
  measure:
    extractor: ship_friction_share
    args: {}
    unit: '%'
  expected: 4 %
  tolerance:
    abs: 0.5 %
  reason: friction torque at 110 RPM over the propeller torque it leaves at full steam; the
    report gives "4 per cent" to one figure (+-0.5 percentage points)
- id: ship.steering.rudder_rate
  statement: Maximum rudder rate 2.32 deg/s (valve fully open)
  source:
    docs: docs/ship.md#steering-gear
    section: TNO report section 3.6
  scenario: ship_turning_35port_22kn
  measure:
    extractor: peak_rate
    args:
      topic: actuators
      field: surfaces.rudder
    unit: deg/s
  expected: 2.32 deg/s
  tolerance:
    rel: 0.02
  reason: 'largest rate of the published rudder angle in a hard-over turn (the valve opens
    fully after about 3 s, then the rate is the full one); 2 %: the rate is differenced from
    samples at the state rate'
- id: ship.steering.rudder_max
  statement: Maximum rudder angle 35 deg to either side
  source:
    docs: docs/ship.md#steering-gear
    section: TNO report section 3.6
  scenario: ship_turning_35port_22kn
  measure:
    extractor: peak_abs
    args:
      topic: actuators
      field: surfaces.rudder
    unit: deg
  expected: 35 deg
  tolerance:
    abs: 0.1 deg
  reason: the largest published rudder angle of the hard-over turn; the gear approaches the
    limit exponentially, 0.1 deg
- id: ship.turning_35port_8kn.advance_L
  statement: Advance at 90 deg, hard rudder (35 deg) turning circle at 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_8kn
  measure:
    key: advance_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  stand_in: &id001
    statement: 'IMO MSC.137(76): advance at most 4.5 L'
    max: 4.5
  cause:
    kind: substitute
    substitute: 'IMO MSC.137(76): advance at most 4.5 L, judged on its own'
    docs: docs/ship.md#manoeuvres
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_8kn.transfer_L
  statement: Transfer at 90 deg, hard rudder (35 deg) turning circle at 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_8kn
  measure:
    key: transfer_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_8kn.tactical_diameter_L
  statement: Tactical diameter, hard rudder (35 deg) turning circle at 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_8kn
  measure:
    key: tactical_diameter_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  stand_in: &id002
    statement: 'IMO MSC.137(76): tactical diameter at most 5 L'
    max: 5.0
  cause:
    kind: substitute
    substitute: 'IMO MSC.137(76): tactical diameter at most 5 L, judged on its own'
    docs: docs/ship.md#manoeuvres
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_8kn.steady_diameter_L
  statement: Steady turning diameter, hard rudder (35 deg) turning circle at 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_8kn
  measure:
    key: steady_diameter_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_8kn.speed_ratio
  statement: Steady speed in the turn over the approach speed, hard rudder (35 deg) turning
    circle at 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_8kn
  measure:
    key: speed_ratio
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_8kn.drift_angle_deg
  statement: Drift angle in the steady turn, hard rudder (35 deg) turning circle at 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_8kn
  measure:
    key: drift_angle_deg
    unit: deg
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_12kn.advance_L
  statement: Advance at 90 deg, hard rudder (35 deg) turning circle at 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_12kn
  measure:
    key: advance_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  stand_in: *id001
  cause:
    kind: substitute
    substitute: 'IMO MSC.137(76): advance at most 4.5 L, judged on its own'
    docs: docs/ship.md#manoeuvres
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_12kn.transfer_L
  statement: Transfer at 90 deg, hard rudder (35 deg) turning circle at 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_12kn
  measure:
    key: transfer_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_12kn.tactical_diameter_L
  statement: Tactical diameter, hard rudder (35 deg) turning circle at 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_12kn
  measure:
    key: tactical_diameter_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  stand_in: *id002
  cause:
    kind: substitute
    substitute: 'IMO MSC.137(76): tactical diameter at most 5 L, judged on its own'
    docs: docs/ship.md#manoeuvres
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_12kn.steady_diameter_L
  statement: Steady turning diameter, hard rudder (35 deg) turning circle at 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_12kn
  measure:
    key: steady_diameter_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_12kn.speed_ratio
  statement: Steady speed in the turn over the approach speed, hard rudder (35 deg) turning
    circle at 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_12kn
  measure:
    key: speed_ratio
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_12kn.drift_angle_deg
  statement: Drift angle in the steady turn, hard rudder (35 deg) turning circle at 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_12kn
  measure:
    key: drift_angle_deg
    unit: deg
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_22kn.advance_L
  statement: Advance at 90 deg, hard rudder (35 deg) turning circle at 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_22kn
  measure:
    key: advance_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  stand_in: *id001
  cause:
    kind: substitute
    substitute: 'IMO MSC.137(76): advance at most 4.5 L, judged on its own'
    docs: docs/ship.md#manoeuvres
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_22kn.transfer_L
  statement: Transfer at 90 deg, hard rudder (35 deg) turning circle at 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_22kn
  measure:
    key: transfer_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_22kn.tactical_diameter_L
  statement: Tactical diameter, hard rudder (35 deg) turning circle at 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_22kn
  measure:
    key: tactical_diameter_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  stand_in: *id002
  cause:
    kind: substitute
    substitute: 'IMO MSC.137(76): tactical diameter at most 5 L, judged on its own'
    docs: docs/ship.md#manoeuvres
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_22kn.steady_diameter_L
  statement: Steady turning diameter, hard rudder (35 deg) turning circle at 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_22kn
  measure:
    key: steady_diameter_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_22kn.speed_ratio
  statement: Steady speed in the turn over the approach speed, hard rudder (35 deg) turning
    circle at 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_22kn
  measure:
    key: speed_ratio
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port_22kn.drift_angle_deg
  statement: Drift angle in the steady turn, hard rudder (35 deg) turning circle at 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, turning-circle figures (curves lost)
  scenario: ship_turning_35port_22kn
  measure:
    key: drift_angle_deg
    unit: deg
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the hard-rudder turning circles at 8, 12 and 22
      kn are plotted in figures of which only captions and axis-tick fragments survive
      (figs. 6-17 are lost)'
- id: ship.turning_35port.speed_independence.tactical_diameter_L
  statement: 'The turning circles show no significant speed dependence: tactical diameter
    at 22 kn over that at 8 kn'
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1 (the statement survives, the curves are lost)
  scenario: ship_turning_35port_22kn
  measure:
    key: tactical_diameter_L
    unit: '1'
    ratio:
      scenario: ship_turning_35port_8kn
      key: tactical_diameter_L
  expected: 1.0 1
  tolerance:
    rel: 0.1
  reason: '"no significant" read as within 10 %; the steering gear and turbine do not scale
    with speed, so some dependence remains'
- id: ship.turning_35port.speed_independence.steady_diameter_L
  statement: 'The turning circles show no significant speed dependence: steady turning diameter
    at 22 kn over that at 8 kn'
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1 (the statement survives, the curves are lost)
  scenario: ship_turning_35port_22kn
  measure:
    key: steady_diameter_L
    unit: '1'
    ratio:
      scenario: ship_turning_35port_8kn
      key: steady_diameter_L
  expected: 1.0 1
  tolerance:
    rel: 0.1
  reason: '"no significant" read as within 10 %; the steering gear and turbine do not scale
    with speed, so some dependence remains'
- id: ship.zigzag_20_20_8kn.first_overshoot_deg
  statement: First overshoot, 20/20 zig-zag at 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_8kn
  measure:
    key: first_overshoot_deg
    unit: deg
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  stand_in: &id003
    statement: 'IMO MSC.137(76): 20/20 first overshoot at most 25 deg'
    max: 25.0
  cause:
    kind: substitute
    substitute: 'IMO MSC.137(76): 20/20 first overshoot at most 25 deg, judged on its
      own'
    docs: docs/ship.md#manoeuvres
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_8kn.second_overshoot_deg
  statement: Second overshoot, 20/20 zig-zag at 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_8kn
  measure:
    key: second_overshoot_deg
    unit: deg
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_8kn.initial_turning_time
  statement: Time to the first execute, 20/20 zig-zag at 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_8kn
  measure:
    key: initial_turning_time
    unit: s
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_8kn.period
  statement: Period (first to third execute), 20/20 zig-zag at 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_8kn
  measure:
    key: period
    unit: s
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_8kn.period_L
  statement: Period in ship lengths travelled, 20/20 zig-zag at 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_8kn
  measure:
    key: period_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_12kn.first_overshoot_deg
  statement: First overshoot, 20/20 zig-zag at 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_12kn
  measure:
    key: first_overshoot_deg
    unit: deg
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  stand_in: *id003
  cause:
    kind: substitute
    substitute: 'IMO MSC.137(76): 20/20 first overshoot at most 25 deg, judged on its
      own'
    docs: docs/ship.md#manoeuvres
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_12kn.second_overshoot_deg
  statement: Second overshoot, 20/20 zig-zag at 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_12kn
  measure:
    key: second_overshoot_deg
    unit: deg
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_12kn.initial_turning_time
  statement: Time to the first execute, 20/20 zig-zag at 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_12kn
  measure:
    key: initial_turning_time
    unit: s
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_12kn.period
  statement: Period (first to third execute), 20/20 zig-zag at 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_12kn
  measure:
    key: period
    unit: s
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_12kn.period_L
  statement: Period in ship lengths travelled, 20/20 zig-zag at 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_12kn
  measure:
    key: period_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_22kn.first_overshoot_deg
  statement: First overshoot, 20/20 zig-zag at 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_22kn
  measure:
    key: first_overshoot_deg
    unit: deg
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  stand_in: *id003
  cause:
    kind: substitute
    substitute: 'IMO MSC.137(76): 20/20 first overshoot at most 25 deg, judged on its
      own'
    docs: docs/ship.md#manoeuvres
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_22kn.second_overshoot_deg
  statement: Second overshoot, 20/20 zig-zag at 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_22kn
  measure:
    key: second_overshoot_deg
    unit: deg
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_22kn.initial_turning_time
  statement: Time to the first execute, 20/20 zig-zag at 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_22kn
  measure:
    key: initial_turning_time
    unit: s
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_22kn.period
  statement: Period (first to third execute), 20/20 zig-zag at 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_22kn
  measure:
    key: period
    unit: s
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.zigzag_20_20_22kn.period_L
  statement: Period in ship lengths travelled, 20/20 zig-zag at 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: TNO report section 4.1, zig-zag figures (curves lost)
  scenario: ship_zigzag_20_20_22kn
  measure:
    key: period_L
    unit: '1'
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: 'TNO report section 4.1: the three 20/20 zig-zag trials are plotted in figures
      of which only captions and axis-tick fragments survive (figs. 6-17 are lost)'
- id: ship.spiral_8kn.course_stable
  statement: 'The ship is course stable at 8 kn: the spiral shows no hysteresis loop (loop
    width at 0 deg of rudder, in r'' = r L/U)'
  source:
    docs: docs/ship.md#spiral-manoeuvres-and-course-stability
    section: TNO report section 4.1, predicted spirals (fig. 13)
  scenario: ship_spiral_25_8kn
  measure:
    key: loop_width_at_zero_prime
    unit: '1'
  expected: 0 1
  tolerance:
    abs: 0.01
  reason: each settled step is within eps = 0.005 in r' of its final value (the settling criterion,
    docs/ship.md#settling-criterion), so a loop narrower than 2 eps is no loop at this resolution
- id: ship.spiral_8kn.steady_yaw_rate_curve
  statement: 'Steady rate of turn against rudder angle at 8 kn (fig. 13): shown here, r at
    0 deg coming from starboard'
  source:
    docs: docs/ship.md#spiral-manoeuvres-and-course-stability
    section: TNO report fig. 13 (curves lost)
  scenario: ship_spiral_25_8kn
  measure:
    key: yaw_rate_at_zero_from_starboard_deg_s
    unit: deg/s
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#spiral-manoeuvres-and-course-stability
    evidence: 'TNO report fig. 13, the predicted spirals at 8, 12 and 22 kn: only axis
      fragments survive (rudder angles to 30-40 deg to either side, rate-of-turn ticks
      0.4, 0.8, 1.2)'
- id: ship.spiral_12kn.course_stable
  statement: 'The ship is course stable at 12 kn: the spiral shows no hysteresis loop (loop
    width at 0 deg of rudder, in r'' = r L/U)'
  source:
    docs: docs/ship.md#spiral-manoeuvres-and-course-stability
    section: TNO report section 4.1, predicted spirals (fig. 13)
  scenario: ship_spiral_25_12kn
  measure:
    key: loop_width_at_zero_prime
    unit: '1'
  expected: 0 1
  tolerance:
    abs: 0.01
  reason: each settled step is within eps = 0.005 in r' of its final value (the settling criterion,
    docs/ship.md#settling-criterion), so a loop narrower than 2 eps is no loop at this resolution
- id: ship.spiral_12kn.steady_yaw_rate_curve
  statement: 'Steady rate of turn against rudder angle at 12 kn (fig. 13): shown here, r at
    0 deg coming from starboard'
  source:
    docs: docs/ship.md#spiral-manoeuvres-and-course-stability
    section: TNO report fig. 13 (curves lost)
  scenario: ship_spiral_25_12kn
  measure:
    key: yaw_rate_at_zero_from_starboard_deg_s
    unit: deg/s
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#spiral-manoeuvres-and-course-stability
    evidence: 'TNO report fig. 13, the predicted spirals at 8, 12 and 22 kn: only axis
      fragments survive (rudder angles to 30-40 deg to either side, rate-of-turn ticks
      0.4, 0.8, 1.2)'
- id: ship.spiral_22kn.course_stable
  statement: 'The ship is course stable at 22 kn: the spiral shows no hysteresis loop (loop
    width at 0 deg of rudder, in r'' = r L/U)'
  source:
    docs: docs/ship.md#spiral-manoeuvres-and-course-stability
    section: TNO report section 4.1, predicted spirals (fig. 13)
  scenario: ship_spiral_25_22kn
  measure:
    key: loop_width_at_zero_prime
    unit: '1'
  expected: 0 1
  tolerance:
    abs: 0.01
  reason: each settled step is within eps = 0.005 in r' of its final value (the settling criterion,
    docs/ship.md#settling-criterion), so a loop narrower than 2 eps is no loop at this resolution
- id: ship.spiral_22kn.steady_yaw_rate_curve
  statement: 'Steady rate of turn against rudder angle at 22 kn (fig. 13): shown here, r at
    0 deg coming from starboard'
  source:
    docs: docs/ship.md#spiral-manoeuvres-and-course-stability
    section: TNO report fig. 13 (curves lost)
  scenario: ship_spiral_25_22kn
  measure:
    key: yaw_rate_at_zero_from_starboard_deg_s
    unit: deg/s
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#spiral-manoeuvres-and-course-stability
    evidence: 'TNO report fig. 13, the predicted spirals at 8, 12 and 22 kn: only axis
      fragments survive (rudder angles to 30-40 deg to either side, rate-of-turn ticks
      0.4, 0.8, 1.2)'
- id: ship.turning_35port_8kn_wind_astern.speed_loss
  statement: 'Turning circle at 8 kn, 35 deg port, true wind 12 m/s, case II, wind from astern:
    speed loss in the turn'
  source:
    docs: docs/ship.md#scenarios
    section: TNO report section 4.2 (results lost)
  scenario: ship_turning_35port_8kn_wind_astern
  measure:
    key: speed_loss
    unit: '1'
  expected: null
  lost: true
  reason: the results of section 4.2 are lost with the end of the OCR; the measured value
    is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#scenarios
    evidence: 'TNO report section 4.2: the wind cases I-IV are defined, their results
      are lost with the end of the OCR'
- id: ship.turning_35port_8kn_wind_astern.steady_diameter_L
  statement: 'Turning circle at 8 kn, 35 deg port, true wind 12 m/s, case II, wind from astern:
    steady loop diameter'
  source:
    docs: docs/ship.md#scenarios
    section: TNO report section 4.2 (results lost)
  scenario: ship_turning_35port_8kn_wind_astern
  measure:
    key: steady_diameter_L
    unit: '1'
  expected: null
  lost: true
  reason: the results of section 4.2 are lost with the end of the OCR; the measured value
    is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#scenarios
    evidence: 'TNO report section 4.2: the wind cases I-IV are defined, their results
      are lost with the end of the OCR'
- id: ship.turning_35port_8kn_wind_head.speed_loss
  statement: 'Turning circle at 8 kn, 35 deg port, true wind 12 m/s, case III, head wind:
    speed loss in the turn'
  source:
    docs: docs/ship.md#scenarios
    section: TNO report section 4.2 (results lost)
  scenario: ship_turning_35port_8kn_wind_head
  measure:
    key: speed_loss
    unit: '1'
  expected: null
  lost: true
  reason: the results of section 4.2 are lost with the end of the OCR; the measured value
    is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#scenarios
    evidence: 'TNO report section 4.2: the wind cases I-IV are defined, their results
      are lost with the end of the OCR'
- id: ship.turning_35port_8kn_wind_head.steady_diameter_L
  statement: 'Turning circle at 8 kn, 35 deg port, true wind 12 m/s, case III, head wind:
    steady loop diameter'
  source:
    docs: docs/ship.md#scenarios
    section: TNO report section 4.2 (results lost)
  scenario: ship_turning_35port_8kn_wind_head
  measure:
    key: steady_diameter_L
    unit: '1'
  expected: null
  lost: true
  reason: the results of section 4.2 are lost with the end of the OCR; the measured value
    is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#scenarios
    evidence: 'TNO report section 4.2: the wind cases I-IV are defined, their results
      are lost with the end of the OCR'
- id: ship.turning_35port_8kn_wind_beam.speed_loss
  statement: 'Turning circle at 8 kn, 35 deg port, true wind 12 m/s, case IV, wind on the
    port beam: speed loss in the turn'
  source:
    docs: docs/ship.md#scenarios
    section: TNO report section 4.2 (results lost)
  scenario: ship_turning_35port_8kn_wind_beam
  measure:
    key: speed_loss
    unit: '1'
  expected: null
  lost: true
  reason: the results of section 4.2 are lost with the end of the OCR; the measured value
    is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#scenarios
    evidence: 'TNO report section 4.2: the wind cases I-IV are defined, their results
      are lost with the end of the OCR'
- id: ship.turning_35port_8kn_wind_beam.steady_diameter_L
  statement: 'Turning circle at 8 kn, 35 deg port, true wind 12 m/s, case IV, wind on the
    port beam: steady loop diameter'
  source:
    docs: docs/ship.md#scenarios
    section: TNO report section 4.2 (results lost)
  scenario: ship_turning_35port_8kn_wind_beam
  measure:
    key: steady_diameter_L
    unit: '1'
  expected: null
  lost: true
  reason: the results of section 4.2 are lost with the end of the OCR; the measured value
    is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#scenarios
    evidence: 'TNO report section 4.2: the wind cases I-IV are defined, their results
      are lost with the end of the OCR'
- id: ship.crash_stop_8kn.track_reach_L
  statement: Track reach, crash stop (full ahead to full astern) from 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: not in the surviving copy of the report (project-defined manoeuvre)
  scenario: ship_crash_stop_8kn
  measure:
    key: track_reach_L
    unit: '1'
  expected: null
  lost: true
  reason: the surviving report has no stopping manoeuvre; the measured value is shown against
    the IMO stand-in where there is one
  stand_in:
    statement: 'IMO MSC.137(76): track reach at most 15 L'
    max: 15.0
  cause:
    kind: substitute
    substitute: 'IMO MSC.137(76): track reach at most 15 L, judged on its own'
    docs: docs/ship.md#manoeuvres
    evidence: the surviving report has no stopping manoeuvre (the crash stop is project-defined),
      so there is no figure to compare
- id: ship.crash_stop_8kn.head_reach_L
  statement: Head reach, crash stop (full ahead to full astern) from 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: not in the surviving copy of the report (project-defined manoeuvre)
  scenario: ship_crash_stop_8kn
  measure:
    key: head_reach_L
    unit: '1'
  expected: null
  lost: true
  reason: the surviving report has no stopping manoeuvre; the measured value is shown against
    the IMO stand-in where there is one
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: the surviving report has no stopping manoeuvre (the crash stop is project-defined),
      so there is no figure to compare
- id: ship.crash_stop_8kn.time_to_stop
  statement: Time to dead in the water, crash stop (full ahead to full astern) from 8 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: not in the surviving copy of the report (project-defined manoeuvre)
  scenario: ship_crash_stop_8kn
  measure:
    key: time_to_stop
    unit: s
  expected: null
  lost: true
  reason: the surviving report has no stopping manoeuvre; the measured value is shown against
    the IMO stand-in where there is one
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: the surviving report has no stopping manoeuvre (the crash stop is project-defined),
      so there is no figure to compare
- id: ship.crash_stop_12kn.track_reach_L
  statement: Track reach, crash stop (full ahead to full astern) from 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: not in the surviving copy of the report (project-defined manoeuvre)
  scenario: ship_crash_stop_12kn
  measure:
    key: track_reach_L
    unit: '1'
  expected: null
  lost: true
  reason: the surviving report has no stopping manoeuvre; the measured value is shown against
    the IMO stand-in where there is one
  stand_in:
    statement: 'IMO MSC.137(76): track reach at most 15 L'
    max: 15.0
  cause:
    kind: substitute
    substitute: 'IMO MSC.137(76): track reach at most 15 L, judged on its own'
    docs: docs/ship.md#manoeuvres
    evidence: the surviving report has no stopping manoeuvre (the crash stop is project-defined),
      so there is no figure to compare
- id: ship.crash_stop_12kn.head_reach_L
  statement: Head reach, crash stop (full ahead to full astern) from 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: not in the surviving copy of the report (project-defined manoeuvre)
  scenario: ship_crash_stop_12kn
  measure:
    key: head_reach_L
    unit: '1'
  expected: null
  lost: true
  reason: the surviving report has no stopping manoeuvre; the measured value is shown against
    the IMO stand-in where there is one
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: the surviving report has no stopping manoeuvre (the crash stop is project-defined),
      so there is no figure to compare
- id: ship.crash_stop_12kn.time_to_stop
  statement: Time to dead in the water, crash stop (full ahead to full astern) from 12 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: not in the surviving copy of the report (project-defined manoeuvre)
  scenario: ship_crash_stop_12kn
  measure:
    key: time_to_stop
    unit: s
  expected: null
  lost: true
  reason: the surviving report has no stopping manoeuvre; the measured value is shown against
    the IMO stand-in where there is one
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: the surviving report has no stopping manoeuvre (the crash stop is project-defined),
      so there is no figure to compare
- id: ship.crash_stop_22kn.track_reach_L
  statement: Track reach, crash stop (full ahead to full astern) from 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: not in the surviving copy of the report (project-defined manoeuvre)
  scenario: ship_crash_stop_22kn
  measure:
    key: track_reach_L
    unit: '1'
  expected: null
  lost: true
  reason: the surviving report has no stopping manoeuvre; the measured value is shown against
    the IMO stand-in where there is one
  stand_in:
    statement: 'IMO MSC.137(76): track reach at most 15 L'
    max: 15.0
  cause:
    kind: substitute
    substitute: 'IMO MSC.137(76): track reach at most 15 L, judged on its own'
    docs: docs/ship.md#manoeuvres
    evidence: the surviving report has no stopping manoeuvre (the crash stop is project-defined),
      so there is no figure to compare
- id: ship.crash_stop_22kn.head_reach_L
  statement: Head reach, crash stop (full ahead to full astern) from 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: not in the surviving copy of the report (project-defined manoeuvre)
  scenario: ship_crash_stop_22kn
  measure:
    key: head_reach_L
    unit: '1'
  expected: null
  lost: true
  reason: the surviving report has no stopping manoeuvre; the measured value is shown against
    the IMO stand-in where there is one
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: the surviving report has no stopping manoeuvre (the crash stop is project-defined),
      so there is no figure to compare
- id: ship.crash_stop_22kn.time_to_stop
  statement: Time to dead in the water, crash stop (full ahead to full astern) from 22 kn
  source:
    docs: docs/ship.md#manoeuvres
    section: not in the surviving copy of the report (project-defined manoeuvre)
  scenario: ship_crash_stop_22kn
  measure:
    key: time_to_stop
    unit: s
  expected: null
  lost: true
  reason: the surviving report has no stopping manoeuvre; the measured value is shown against
    the IMO stand-in where there is one
  cause:
    kind: substitute
    substitute: 'no published figure: the measured value is listed for reference'
    docs: docs/ship.md#known-limits
    evidence: the surviving report has no stopping manoeuvre (the crash stop is project-defined),
      so there is no figure to compare
