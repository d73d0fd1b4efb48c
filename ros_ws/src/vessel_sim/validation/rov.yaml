# Validation statements: inspection ROV (harbour-inspection report slides).
# Fixed before anything was measured (scripts/validate; schema in validation/README.md).
# Each row: one quantitative statement of the source as the project's documents give it, the
# run or library extractor that measures it, the expected value, the tolerance and why;
# `lost: true` where the source's figure is lost.
rows:
- id: rov.identification.surge_forward.linear
  statement: 'Identified linear drag, surge forward: 4.26 N s/m'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: surge
      direction: forward
      term: linear
    unit: N s/m
  expected: 4.26 N s/m
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.surge_forward.quadratic
  statement: 'Identified quadratic drag, surge forward: 46.07 N s^2/m^2'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: surge
      direction: forward
      term: quadratic
    unit: N s^2/m^2
  expected: 46.07 N s^2/m^2
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.surge_backward.linear
  statement: 'Identified linear drag, surge backward: 9.55 N s/m'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: surge
      direction: backward
      term: linear
    unit: N s/m
  expected: 9.55 N s/m
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.surge_backward.quadratic
  statement: 'Identified quadratic drag, surge backward: 62.26 N s^2/m^2'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: surge
      direction: backward
      term: quadratic
    unit: N s^2/m^2
  expected: 62.26 N s^2/m^2
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.sway_starboard.linear
  statement: 'Identified linear drag, sway starboard: 5.95 N s/m'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: sway
      direction: starboard
      term: linear
    unit: N s/m
  expected: 5.95 N s/m
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.sway_starboard.quadratic
  statement: 'Identified quadratic drag, sway starboard: 514.57 N s^2/m^2'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: sway
      direction: starboard
      term: quadratic
    unit: N s^2/m^2
  expected: 514.57 N s^2/m^2
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.sway_port.linear
  statement: 'Identified linear drag, sway port: 3.59 N s/m'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: sway
      direction: port
      term: linear
    unit: N s/m
  expected: 3.59 N s/m
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.sway_port.quadratic
  statement: 'Identified quadratic drag, sway port: 327.89 N s^2/m^2'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: sway
      direction: port
      term: quadratic
    unit: N s^2/m^2
  expected: 327.89 N s^2/m^2
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.heave_up.linear
  statement: 'Identified linear drag, heave up: 10.55 N s/m'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: heave
      direction: up
      term: linear
    unit: N s/m
  expected: 10.55 N s/m
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.heave_up.quadratic
  statement: 'Identified quadratic drag, heave up: 63.49 N s^2/m^2'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: heave
      direction: up
      term: quadratic
    unit: N s^2/m^2
  expected: 63.49 N s^2/m^2
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.heave_down.linear
  statement: 'Identified linear drag, heave down: 10.7 N s/m'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: heave
      direction: down
      term: linear
    unit: N s/m
  expected: 10.7 N s/m
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.heave_down.quadratic
  statement: 'Identified quadratic drag, heave down: 219.71 N s^2/m^2'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: heave
      direction: down
      term: quadratic
    unit: N s^2/m^2
  expected: 219.71 N s^2/m^2
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.yaw_starboard.linear
  statement: 'Identified linear drag, yaw starboard: 1.76 N m s/rad'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: yaw
      direction: starboard
      term: linear
    unit: N m s/rad
  expected: 1.76 N m s/rad
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.yaw_starboard.quadratic
  statement: 'Identified quadratic drag, yaw starboard: 6.51 N m s^2/rad^2'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: yaw
      direction: starboard
      term: quadratic
    unit: N m s^2/rad^2
  expected: 6.51 N m s^2/rad^2
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.yaw_port.linear
  statement: 'Identified linear drag, yaw port: 0.76 N m s/rad'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: yaw
      direction: port
      term: linear
    unit: N m s/rad
  expected: 0.76 N m s/rad
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.yaw_port.quadratic
  statement: 'Identified quadratic drag, yaw port: 11.15 N m s^2/rad^2'
  source:
    docs: docs/rov.md#direction-dependent-drag
    section: 'report slides: identified parameters table (assignment of pairs to directions
      reconstructed)'
  measure:
    extractor: rov_identified_drag
    args:
      axis: yaw
      direction: port
      term: quadratic
    unit: N m s^2/rad^2
  expected: 11.15 N m s^2/rad^2
  tolerance:
    rel: 0.03
  reason: 'the identification (steady runs at five thrust levels, least squares with a constant
    term as the slides'' model has) reads the drag back through the closed plant: heel, pitch
    and the thrusters'' inflow perturb the steady states a little; 3 % is what such a fit
    of a two-term law resolves, not a statement of the slides'
- id: rov.identification.sway_inertia
  statement: 'Sway identification row "105 / 0.3664 / 33.4245 / -0.0013 / 0.4726": an inertia
    of about 105 kg (80 kg plus added mass)'
  source:
    docs: docs/rov.md#choices-where-the-source-is-lost
    section: 'report slides: sway identification row (only its first figure is readable)'
  measure:
    extractor: rov_identified_inertia
    args:
      axis: sway
    unit: kg
  expected: 105 kg
  tolerance:
    rel: 0.05
  reason: the row gives 105 to three figures; 5 % covers an inertia fitted from a transient
    with the shaft lag in it
  cause:
    kind: model-departure
    docs: docs/rov.md#known-limits
    evidence: the model's sway inertia is 130 kg, a choice for the larger added mass broadside;
      the surviving sway row's 105 kg is its surge inertia (docs/rov.md#choices-where-the-source-is-lost),
      and the fit reads the model's sway transient back as 130 kg
- id: rov.thrust_table.surge.0v7
  statement: 'Measured total surge force at 0.7 V: 1.56 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: surge
      voltage: 0.7
    unit: N
  expected: 1.56 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.surge.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the surge force proportional to the voltage: from the
      table''s own 3.0 V row, 68.67 N x 0.7/3.0 = 16.02 N, against the table''s 1.56 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages)'
- id: rov.thrust_table.surge.0v8
  statement: 'Measured total surge force at 0.8 V: 2.35 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: surge
      voltage: 0.8
    unit: N
  expected: 2.35 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.surge.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the surge force proportional to the voltage: from the
      table''s own 3.0 V row, 68.67 N x 0.8/3.0 = 18.31 N, against the table''s 2.35 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages)'
- id: rov.thrust_table.surge.0v9
  statement: 'Measured total surge force at 0.9 V: 3.13 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: surge
      voltage: 0.9
    unit: N
  expected: 3.13 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.surge.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the surge force proportional to the voltage: from the
      table''s own 3.0 V row, 68.67 N x 0.9/3.0 = 20.60 N, against the table''s 3.13 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages)'
- id: rov.thrust_table.surge.1v0
  statement: 'Measured total surge force at 1.0 V: 3.92 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: surge
      voltage: 1.0
    unit: N
  expected: 3.92 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.surge.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the surge force proportional to the voltage: from the
      table''s own 3.0 V row, 68.67 N x 1/3.0 = 22.89 N, against the table''s 3.92 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages)'
- id: rov.thrust_table.surge.1v5
  statement: 'Measured total surge force at 1.5 V: 9.81 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: surge
      voltage: 1.5
    unit: N
  expected: 9.81 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.surge.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the surge force proportional to the voltage: from the
      table''s own 3.0 V row, 68.67 N x 1.5/3.0 = 34.34 N, against the table''s 9.81 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages)'
- id: rov.thrust_table.surge.3v0
  statement: 'Measured total surge force at 3.0 V: 68.67 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: surge
      voltage: 3.0
    unit: N
  expected: 68.67 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
- id: rov.thrust_table.sway.0v7
  statement: 'Measured total sway force at 0.7 V: 0.39 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: sway
      voltage: 0.7
    unit: N
  expected: 0.39 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.sway.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the sway force proportional to the voltage: from the
      table''s own 3.0 V row, 17.16 N x 0.7/3.0 = 4.00 N, against the table''s 0.39 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.sway.3v0)'
- id: rov.thrust_table.sway.0v8
  statement: 'Measured total sway force at 0.8 V: 0.58 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: sway
      voltage: 0.8
    unit: N
  expected: 0.58 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.sway.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the sway force proportional to the voltage: from the
      table''s own 3.0 V row, 17.16 N x 0.8/3.0 = 4.58 N, against the table''s 0.58 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.sway.3v0)'
- id: rov.thrust_table.sway.0v9
  statement: 'Measured total sway force at 0.9 V: 0.78 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: sway
      voltage: 0.9
    unit: N
  expected: 0.78 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.sway.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the sway force proportional to the voltage: from the
      table''s own 3.0 V row, 17.16 N x 0.9/3.0 = 5.15 N, against the table''s 0.78 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.sway.3v0)'
- id: rov.thrust_table.sway.1v0
  statement: 'Measured total sway force at 1.0 V: 0.98 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: sway
      voltage: 1.0
    unit: N
  expected: 0.98 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.sway.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the sway force proportional to the voltage: from the
      table''s own 3.0 V row, 17.16 N x 1/3.0 = 5.72 N, against the table''s 0.98 N; the
      table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources). The
      model keeps the equation (its commands are thrusts, no user drives voltages); the
      rest of its difference is the thruster geometry (rov.thrust_table.sway.3v0)'
- id: rov.thrust_table.sway.1v5
  statement: 'Measured total sway force at 1.5 V: 2.45 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: sway
      voltage: 1.5
    unit: N
  expected: 2.45 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.sway.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the sway force proportional to the voltage: from the
      table''s own 3.0 V row, 17.16 N x 1.5/3.0 = 8.58 N, against the table''s 2.45 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.sway.3v0)'
- id: rov.thrust_table.sway.3v0
  statement: 'Measured total sway force at 3.0 V: 17.16 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: sway
      voltage: 3.0
    unit: N
  expected: 17.16 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: substitute
    substitute: the thruster geometry e = 45 deg, L3 = L4 = 0.30 m and the astern thrust
      at 0.7 of ahead (project choices)
    docs: docs/rov.md#choices-where-the-source-is-lost
    evidence: 'the slides give no thruster geometry and their table fixes none: its heave/surge
      ratio at 3.0 V, 0.866, means e = 60 deg, and its sway/surge ratio, 0.25, then contradicts
      cos 60 deg = 0.5; with the substitute geometry F3 and F4 push 34.4 N at 3.0 V, F3
      astern at 0.7 of it, so (1 + 0.7) x 34.4 N x cos 45 deg = 41.4 N of sway'
- id: rov.thrust_table.heave.0v7
  statement: 'Measured total heave force at 0.7 V: 1.35 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: heave
      voltage: 0.7
    unit: N
  expected: 1.35 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.heave.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the heave force proportional to the voltage: from the
      table''s own 3.0 V row, 59.46 N x 0.7/3.0 = 13.87 N, against the table''s 1.35 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.heave.3v0)'
- id: rov.thrust_table.heave.0v8
  statement: 'Measured total heave force at 0.8 V: 2.03 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: heave
      voltage: 0.8
    unit: N
  expected: 2.03 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.heave.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the heave force proportional to the voltage: from the
      table''s own 3.0 V row, 59.46 N x 0.8/3.0 = 15.86 N, against the table''s 2.03 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.heave.3v0)'
- id: rov.thrust_table.heave.0v9
  statement: 'Measured total heave force at 0.9 V: 2.71 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: heave
      voltage: 0.9
    unit: N
  expected: 2.71 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.heave.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the heave force proportional to the voltage: from the
      table''s own 3.0 V row, 59.46 N x 0.9/3.0 = 17.84 N, against the table''s 2.71 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.heave.3v0)'
- id: rov.thrust_table.heave.1v0
  statement: 'Measured total heave force at 1.0 V: 3.39 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: heave
      voltage: 1.0
    unit: N
  expected: 3.39 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.heave.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the heave force proportional to the voltage: from the
      table''s own 3.0 V row, 59.46 N x 1/3.0 = 19.82 N, against the table''s 3.39 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.heave.3v0)'
- id: rov.thrust_table.heave.1v5
  statement: 'Measured total heave force at 1.5 V: 8.49 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: heave
      voltage: 1.5
    unit: N
  expected: 8.49 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.heave.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the heave force proportional to the voltage: from the
      table''s own 3.0 V row, 59.46 N x 1.5/3.0 = 29.73 N, against the table''s 8.49 N;
      the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.heave.3v0)'
- id: rov.thrust_table.heave.3v0
  statement: 'Measured total heave force at 3.0 V: 59.46 N'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: heave
      voltage: 3.0
    unit: N
  expected: 59.46 N
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: substitute
    substitute: the thruster geometry e = 45 deg, L3 = L4 = 0.30 m and the astern thrust
      at 0.7 of ahead (project choices)
    docs: docs/rov.md#choices-where-the-source-is-lost
    evidence: 'the slides give no thruster geometry and their table fixes none: its heave/surge
      ratio at 3.0 V, 0.866, means e = 60 deg, and its sway/surge ratio, 0.25, then contradicts
      cos 60 deg = 0.5; with the substitute geometry 2 x 34.4 N x sin 45 deg = 48.7 N
      of heave at 3.0 V'
- id: rov.thrust_table.yaw.0v7
  statement: 'Measured total yaw moment at 0.7 V: 0.29 N m'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: yaw
      voltage: 0.7
    unit: N m
  expected: 0.29 N m
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.yaw.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the yaw moment proportional to the voltage: from the
      table''s own 3.0 V row, 12.7 N m x 0.7/3.0 = 2.96 N m, against the table''s 0.29
      N m; the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.yaw.3v0)'
- id: rov.thrust_table.yaw.0v8
  statement: 'Measured total yaw moment at 0.8 V: 0.43 N m'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: yaw
      voltage: 0.8
    unit: N m
  expected: 0.43 N m
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.yaw.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the yaw moment proportional to the voltage: from the
      table''s own 3.0 V row, 12.7 N m x 0.8/3.0 = 3.39 N m, against the table''s 0.43
      N m; the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.yaw.3v0)'
- id: rov.thrust_table.yaw.0v9
  statement: 'Measured total yaw moment at 0.9 V: 0.58 N m'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: yaw
      voltage: 0.9
    unit: N m
  expected: 0.58 N m
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.yaw.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the yaw moment proportional to the voltage: from the
      table''s own 3.0 V row, 12.7 N m x 0.9/3.0 = 3.81 N m, against the table''s 0.58
      N m; the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.yaw.3v0)'
- id: rov.thrust_table.yaw.1v0
  statement: 'Measured total yaw moment at 1.0 V: 0.72 N m'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: yaw
      voltage: 1.0
    unit: N m
  expected: 0.72 N m
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.yaw.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the yaw moment proportional to the voltage: from the
      table''s own 3.0 V row, 12.7 N m x 1/3.0 = 4.23 N m, against the table''s 0.72 N
      m; the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.yaw.3v0)'
- id: rov.thrust_table.yaw.1v5
  statement: 'Measured total yaw moment at 1.5 V: 1.81 N m'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: yaw
      voltage: 1.5
    unit: N m
  expected: 1.81 N m
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: source-inconsistent
    sibling: rov.thrust_table.yaw.motor_equation
    evidence: 'the slides'' motor equation at steady state (k_q Omega|Omega| = k_v V,
      thrust ~ Omega|Omega|) makes the yaw moment proportional to the voltage: from the
      table''s own 3.0 V row, 12.7 N m x 1.5/3.0 = 6.35 N m, against the table''s 1.81
      N m; the table''s six rows rise like V^2.55 (python -m vessel_sim.validation.sources).
      The model keeps the equation (its commands are thrusts, no user drives voltages);
      the rest of its difference is the thruster geometry (rov.thrust_table.yaw.3v0)'
- id: rov.thrust_table.yaw.3v0
  statement: 'Measured total yaw moment at 3.0 V: 12.7 N m'
  source:
    docs: docs/rov.md#thrust-and-limits
    section: 'report slides: thrust against input voltage table'
  measure:
    extractor: rov_thrust_at_voltage
    args:
      axis: yaw
      voltage: 3.0
    unit: N m
  expected: 12.7 N m
  tolerance:
    rel: 0.1
  reason: 'steady bollard thrust of the thrusters of that axis held at the voltage (distribution
    table signs); 10 %: a bollard measurement of small thrusts on a test rig, printed to three
    figures'
  cause:
    kind: substitute
    substitute: the thruster geometry e = 45 deg, L3 = L4 = 0.30 m and the astern thrust
      at 0.7 of ahead (project choices)
    docs: docs/rov.md#choices-where-the-source-is-lost
    evidence: the slides give no lever arms; the table's yaw/surge ratio at 3.0 V (12.7
      N m over 68.67 N, 0.185 m) would mean L3 + L4 = 0.37 m with equal thrust ahead and
      astern; with the substitute L3 = L4 = 0.30 m and F2 astern at 0.7 of F1, (1 + 0.7)
      x 34.4 N x 0.30 m = 17.6 N m at 3.0 V
- id: rov.thrust_table.surge.motor_equation
  statement: 'The slides'' motor equation dOmega/dt = k_v V - k_q Omega|Omega| at steady
    state, with the thrust ~ Omega|Omega|: the surge force proportional to the voltage,
    T ~ V^1'
  source:
    docs: docs/rov.md#shaft-dynamics-and-speed-loop
    section: 'report slides: motor model'
  measure:
    extractor: rov_thrust_exponent
    args:
      axis: surge
      voltages:
      - 0.7
      - 0.8
      - 0.9
      - 1.0
      - 1.5
      - 3.0
    unit: '1'
  expected: 1 1
  tolerance:
    abs: 0.02
  reason: 'n of the model''s steady bollard force ~ V^n (least squares on the logarithms)
    over the table''s six voltages; the equation''s steady state gives exactly 1: 0.02'
- id: rov.thrust_table.sway.motor_equation
  statement: 'The slides'' motor equation dOmega/dt = k_v V - k_q Omega|Omega| at steady
    state, with the thrust ~ Omega|Omega|: the sway force proportional to the voltage,
    T ~ V^1'
  source:
    docs: docs/rov.md#shaft-dynamics-and-speed-loop
    section: 'report slides: motor model'
  measure:
    extractor: rov_thrust_exponent
    args:
      axis: sway
      voltages:
      - 0.7
      - 0.8
      - 0.9
      - 1.0
      - 1.5
      - 3.0
    unit: '1'
  expected: 1 1
  tolerance:
    abs: 0.02
  reason: 'n of the model''s steady bollard force ~ V^n (least squares on the logarithms)
    over the table''s six voltages; the equation''s steady state gives exactly 1: 0.02'
- id: rov.thrust_table.heave.motor_equation
  statement: 'The slides'' motor equation dOmega/dt = k_v V - k_q Omega|Omega| at steady
    state, with the thrust ~ Omega|Omega|: the heave force proportional to the voltage,
    T ~ V^1'
  source:
    docs: docs/rov.md#shaft-dynamics-and-speed-loop
    section: 'report slides: motor model'
  measure:
    extractor: rov_thrust_exponent
    args:
      axis: heave
      voltages:
      - 0.7
      - 0.8
      - 0.9
      - 1.0
      - 1.5
      - 3.0
    unit: '1'
  expected: 1 1
  tolerance:
    abs: 0.02
  reason: 'n of the model''s steady bollard force ~ V^n (least squares on the logarithms)
    over the table''s six voltages; the equation''s steady state gives exactly 1: 0.02'
- id: rov.thrust_table.yaw.motor_equation
  statement: 'The slides'' motor equation dOmega/dt = k_v V - k_q Omega|Omega| at steady
    state, with the thrust ~ Omega|Omega|: the yaw moment proportional to the voltage,
    T ~ V^1'
  source:
    docs: docs/rov.md#shaft-dynamics-and-speed-loop
    section: 'report slides: motor model'
  measure:
    extractor: rov_thrust_exponent
    args:
      axis: yaw
      voltages:
      - 0.7
      - 0.8
      - 0.9
      - 1.0
      - 1.5
      - 3.0
    unit: '1'
  expected: 1 1
  tolerance:
    abs: 0.02
  reason: 'n of the model''s steady bollard moment ~ V^n (least squares on the logarithms)
    over the table''s six voltages; the equation''s steady state gives exactly 1: 0.02'
- id: rov.speed.max_ahead
  statement: Maximum speed 0.8 m/s
  source:
    docs: docs/rov.md#source-study
    section: 'report slides: vehicle table'
  scenario: rov_speed_trial
  measure:
    key: top_speed_m_s
    unit: m/s
  expected: 0.8 m/s
  tolerance:
    rel: 0.1
  reason: 'steady speed ahead with both horizontal thrusters at their 100 N limit, calm water,
    with the 130 m tether paid out across the run (rov_speed_trial); 10 %: a rounded figure of a
    vehicle table'
