# Validation statements: submarine (Drurey 1975 thesis).
# Fixed before anything was measured (scripts/validate; schema in validation/README.md).
# Each row: one quantitative statement of the source as the project's documents give it, the
# run or library extractor that measures it, the expected value, the tolerance and why;
# `lost: true` where the source's figure is lost.
rows:
- id: submarine.s1.reversal_pitch
  statement: 'NSRDC vertical overshoot: stern planes +20 deg, reversed when the pitch reaches
    5 deg (bow down)'
  source:
    docs: docs/submarine.md#vertical-overshoot-manoeuvre
    section: Drurey 1975 thesis L567-581, Figs II-4, II-5
  scenario: submarine_s1_vertical_overshoot
  measure:
    key: pitch_at_reversal_deg
    unit: deg
  expected: -5 deg
  tolerance:
    abs: 0.5 deg
  reason: 'the reversal is ordered at the 10 Hz control tick after the check pitch is passed
    and the planes move at 5 deg/s: 0.5 deg'
- id: submarine.s1.overshoot_pitch_deg
  statement: 'Vertical overshoot "compared favorably" with the NSRDC program: overshoot pitch
    after the reversal'
  source:
    docs: docs/submarine.md#vertical-overshoot-manoeuvre
    section: Drurey 1975 thesis Figs II-4, II-5 (curves lost, no numbers in the text)
  scenario: submarine_s1_vertical_overshoot
  measure:
    key: overshoot_pitch_deg
    unit: deg
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the value measured on the substitute hull is listed
      for reference'
    docs: docs/submarine.md#substitute-hull-and-coefficients
    evidence: 'Drurey 1975 thesis Figs II-4, II-5 (curves lost, no numbers in the text):
      the figure is lost; only its caption and axis ticks survive in the OCR, and the
      text gives no number'
- id: submarine.s1.overshoot_depth_ft
  statement: 'Vertical overshoot "compared favorably" with the NSRDC program: depth overshoot
    after the reversal'
  source:
    docs: docs/submarine.md#vertical-overshoot-manoeuvre
    section: Drurey 1975 thesis Figs II-4, II-5 (curves lost, no numbers in the text)
  scenario: submarine_s1_vertical_overshoot
  measure:
    key: overshoot_depth_ft
    unit: ft
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the value measured on the substitute hull is listed
      for reference'
    docs: docs/submarine.md#substitute-hull-and-coefficients
    evidence: 'Drurey 1975 thesis Figs II-4, II-5 (curves lost, no numbers in the text):
      the figure is lost; only its caption and axis ticks survive in the OCR, and the
      text gives no number'
- id: submarine.s2.flooded_amount
  statement: Flood the auxiliary tank at 3860 lb/min until it holds 2000 lb (31.1 s)
  source:
    docs: docs/submarine.md#scenarios
    section: Drurey 1975 thesis L632-652
  scenario: submarine_s2_flood_auxiliary
  measure:
    key: tank_auxiliary_final_lb
    unit: lb
  expected: 2000 lb
  tolerance:
    abs: 10 lb
  reason: 'the order stops at a plant step (0.02 s: 1.3 lb of flow); 10 lb'
- id: submarine.s2.pitch_change
  statement: 2000 lb flooded into the auxiliary tank changes the trim pitch by 2.7 deg (against
    the same run without flooding, planes fixed)
  source:
    docs: docs/submarine.md#scenarios
    section: Drurey 1975 thesis section II, Figs II-7, II-8 (the run is not named; S2 taken)
  scenario: submarine_s2_flood_auxiliary
  measure:
    key: final_pitch_deg
    unit: deg
    minus:
      scenario: submarine_s4_baseline
      set:
      - duration=250.0
      key: final_pitch_deg
  expected: -2.7 deg
  tolerance:
    rel: 0.5
  reason: 'the hull is a substitute (NPS AUV II coefficients scaled to 150 ft, the thesis''s
    boat being lost): only the order of magnitude can carry over, a factor of 2 (-50 % / +100
    %); the heavier boat pitches bow down relative to the light baseline (sign inferred)'
  cause:
    kind: substitute
    substitute: the NPS AUV II set scaled to 150 ft (the thesis's boat and coefficients
      are lost)
    docs: docs/submarine.md#substitute-hull-and-coefficients
    evidence: 'the 2000 lb go into the auxiliary tank at the CG and add no moment; with
      the planes fixed they act through the heave velocity they cause, which the substitute
      set''s Munk moment M''w = +0.10 turns bow up: +0.39 deg against the baseline after
      250 s (4.39 against 4.00 deg; -0.03 deg with M''w = 0), where the thesis''s boat
      pitched 2.7 deg, bow down by the row''s inferred sign'
- id: submarine.s3.response
  statement: 'Pump auxiliary to sea with the planes fixed: pitch and depth histories (the
    amount pumped is not stated)'
  source:
    docs: docs/submarine.md#scenarios
    section: Drurey 1975 thesis L653-657, Figs II-9, II-10 (curves lost)
  scenario: submarine_s3_pump_auxiliary
  measure:
    key: max_rise_ft
    unit: ft
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the value measured on the substitute hull is listed
      for reference'
    docs: docs/submarine.md#substitute-hull-and-coefficients
    evidence: 'Drurey 1975 thesis L653-657, Figs II-9, II-10 (curves lost): the figure
      is lost; only its caption and axis ticks survive in the OCR, and the text gives
      no number'
- id: submarine.s4.free_rise
  statement: 'With zero planes and no ballast change the boat pitches up and rises freely:
    240 ft in 3.5 min'
  source:
    docs: docs/submarine.md#scenarios
    section: Drurey 1975 thesis L657-665, Fig II-11 (the run is not named; S4 taken)
  scenario: submarine_s4_baseline
  measure:
    key: max_rise_ft
    unit: ft
  expected: 240 ft
  tolerance:
    rel: 0.5
  reason: 'the hull is a substitute (NPS AUV II coefficients scaled to 150 ft, the thesis''s
    boat being lost): only the order of magnitude can carry over, a factor of 2 (-50 % / +100
    %); run for 3.5 min (210 s)'
  set:
  - duration=210.0
- id: submarine.s4.pitch_up
  statement: With zero planes and no ballast change the boat assumes a bow-up angle
  source:
    docs: docs/submarine.md#scenarios
    section: Drurey 1975 thesis L658-665, Fig II-11
  scenario: submarine_s4_baseline
  measure:
    key: max_pitch_deg
    unit: deg
  expected: null
  tolerance:
    min: 0.5 deg
  reason: the figure is lost; "assumed an up angle" is read as at least 0.5 deg bow up, more
    than the pitch sensor noise and the attitude a level boat keeps
- id: submarine.s4.speed_below_ordered
  statement: The actual speed was always slightly lower than the ordered speed (25.33 ft/s)
  source:
    docs: docs/submarine.md#propulsion
    section: Drurey 1975 thesis L390-392
  scenario: submarine_s4_baseline
  measure:
    key: final_speed_ft_s
    unit: ft/s
  expected: null
  tolerance:
    min: 24.06 ft/s
    max: 25.33 ft/s
  reason: '"slightly lower" read as below the ordered speed and within 5 % of it'
  cause:
    kind: substitute
    substitute: the substitute set's propulsion X = h l^2 Cd0 (u_c^2 - u^2) and its X
      terms (the thesis's twelve propulsion constants are lost)
    docs: docs/submarine.md#propulsion
    evidence: 'thrust equals resistance at the ordered speed, and the set''s positive
      X''ww = +0.17 adds forward force at the light boat''s angle of attack as it rises
      with its planes at zero: 25.343 ft/s, 0.05 % above the ordered 25.33 ft/s (25.331
      ft/s with X''ww = 0)'
- id: submarine.s5.response
  statement: 'Trim shift from the after to the forward trim tank with the planes fixed: pitch
    and depth histories (amount not stated)'
  source:
    docs: docs/submarine.md#scenarios
    section: Drurey 1975 thesis L666-668, Figs II-12, II-13 (curves lost)
  scenario: submarine_s5_trim_shift_forward
  measure:
    key: final_pitch_deg
    unit: deg
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the value measured on the substitute hull is listed
      for reference'
    docs: docs/submarine.md#substitute-hull-and-coefficients
    evidence: 'Drurey 1975 thesis L666-668, Figs II-12, II-13 (curves lost): the figure
      is lost; only its caption and axis ticks survive in the OCR, and the text gives
      no number'
- id: submarine.s6.wrong_direction
  statement: 'LQR with C, D, E = 1, 100, 1, ordered 10 ft deeper: the boat pitches in the
    wrong direction (bow up)'
  source:
    docs: docs/submarine.md#drurey1975-mode
    section: Drurey 1975 thesis L1474-1512, Figs III-8 to III-13
  scenario: submarine_s6_weak_pitch_weight
  measure:
    key: max_pitch_deg
    unit: deg
  expected: null
  tolerance:
    min: 1 deg
  reason: the figures are lost; "wrong direction" read as more than 1 deg bow up while ordered
    deeper
- id: submarine.s7.wrong_direction
  statement: 'LQR with C, D, E = 10, 300, 1, ordered 10 ft deeper: the boat pitches in the
    wrong direction (bow up)'
  source:
    docs: docs/submarine.md#drurey1975-mode
    section: Drurey 1975 thesis L1474-1512, Figs III-8 to III-13
  scenario: submarine_s7_medium_pitch_weight
  measure:
    key: max_pitch_deg
    unit: deg
  expected: null
  tolerance:
    min: 1 deg
  reason: the figures are lost; "wrong direction" read as more than 1 deg bow up while ordered
    deeper
- id: submarine.s6.plane_angles
  statement: The unconstrained LQR (C, D, E = 1, 100, 1) drives the planes to -80 deg (stern)
  source:
    docs: docs/submarine.md#control-surfaces
    section: Drurey 1975 thesis L1474-1487, Figs III-8 to III-10
  scenario: submarine_s6_weak_pitch_weight
  measure:
    key: max_abs_stern_planes_deg
    unit: deg
  expected: 80 deg
  tolerance:
    rel: 0.25
  reason: 'magnitude only (the plant limits the planes to 25 deg, the thesis''s limits being
    lost); 25 %: read from the text of a lost figure'
  cause:
    kind: model-departure
    docs: docs/submarine.md#known-limits
    evidence: 'the plant limits the planes to +-25 deg in every run (the thesis gives
      no limits; its unconstrained design drove them to -80 deg): the measured 25.0 deg
      is that limit, the order is beyond it'
- id: submarine.s7.limit_cycle
  statement: With plane limits the C, D, E = 10, 300, 1 design limit-cycles (figure only)
  source:
    docs: docs/submarine.md#drurey1975-mode
    section: Drurey 1975 thesis L1489-1512 (curves lost)
  scenario: submarine_s7_medium_pitch_weight
  measure:
    key: max_abs_fairwater_planes_deg
    unit: deg
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the value measured on the substitute hull is listed
      for reference'
    docs: docs/submarine.md#substitute-hull-and-coefficients
    evidence: 'Drurey 1975 thesis L1489-1512 (curves lost): the figure is lost; only its
      caption and axis ticks survive in the OCR, and the text gives no number'
- id: submarine.s8.overshoot_ft
  statement: 'Final design (C, D, E = 10, 3000, 1, limiter, filter), 20 ft deeper: depth overshoot'
  source:
    docs: docs/submarine.md#drurey1975-mode
    section: Drurey 1975 thesis L1514-1553, Figs III-15 to III-17 (curves lost)
  scenario: submarine_s8_depth_change
  measure:
    key: overshoot_ft
    unit: ft
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the value measured on the substitute hull is listed
      for reference'
    docs: docs/submarine.md#substitute-hull-and-coefficients
    evidence: 'Drurey 1975 thesis L1514-1553, Figs III-15 to III-17 (curves lost): the
      figure is lost; only its caption and axis ticks survive in the OCR, and the text
      gives no number'
- id: submarine.s8.time_to_new_depth_s
  statement: 'Final design (C, D, E = 10, 3000, 1, limiter, filter), 20 ft deeper: time to
    the new depth (within 1 ft)'
  source:
    docs: docs/submarine.md#drurey1975-mode
    section: Drurey 1975 thesis L1514-1553, Figs III-15 to III-17 (curves lost)
  scenario: submarine_s8_depth_change
  measure:
    key: time_to_new_depth_s
    unit: s
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the value measured on the substitute hull is listed
      for reference'
    docs: docs/submarine.md#substitute-hull-and-coefficients
    evidence: 'Drurey 1975 thesis L1514-1553, Figs III-15 to III-17 (curves lost): the
      figure is lost; only its caption and axis ticks survive in the OCR, and the text
      gives no number'
- id: submarine.s8.steady_depth_error_ft
  statement: 'Final design (C, D, E = 10, 3000, 1, limiter, filter), 20 ft deeper: steady
    depth error'
  source:
    docs: docs/submarine.md#drurey1975-mode
    section: Drurey 1975 thesis L1514-1553, Figs III-15 to III-17 (curves lost)
  scenario: submarine_s8_depth_change
  measure:
    key: steady_depth_error_ft
    unit: ft
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the value measured on the substitute hull is listed
      for reference'
    docs: docs/submarine.md#substitute-hull-and-coefficients
    evidence: 'Drurey 1975 thesis L1514-1553, Figs III-15 to III-17 (curves lost): the
      figure is lost; only its caption and axis ticks survive in the OCR, and the text
      gives no number'
- id: submarine.s9.fairwater_light
  statement: 'Depth keeping at 15 kn: the (light) boat holds depth with about -4 deg of fairwater
    planes'
  source:
    docs: docs/submarine.md#asymmetry-terms
    section: Drurey 1975 thesis L1555-1568, L1586-1590, Figs III-18 to III-20
  scenario: submarine_s9_depth_keeping
  measure:
    key: steady_fairwater_planes_deg
    unit: deg
  expected: -4 deg
  tolerance:
    abs: 0.5 deg
  reason: the asymmetry Z*, M* are reconstructed from this statement in open-loop level flight;
    in closed loop "about -4 deg" within 0.5 deg
  cause:
    kind: substitute
    substitute: the asymmetry Z'*, M'* reconstructed for open-loop level flight at 15
      kn with -4 deg fairwater and +0.5 deg stern planes, on the substitute hull
    docs: docs/submarine.md#asymmetry-terms
    evidence: 'the drurey1975 autopilot has no integral action and holds the boat 0.088
      deg bow up (0.36 ft off its depth); level flight at that pitch needs 0.519 deg stern
      and -5.069 deg fairwater planes on this hull (the steady balance of the model''s
      forces; measured 0.520 and -5.066 deg): 12 deg of fairwater per degree of angle
      of attack'
- id: submarine.s9.steady_depth_error
  statement: 'Depth keeping: steady-state errors'
  source:
    docs: docs/submarine.md#drurey1975-mode
    section: Drurey 1975 thesis Figs III-18 to III-20 (curves lost)
  scenario: submarine_s9_depth_keeping
  measure:
    key: steady_depth_error_ft
    unit: ft
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the value measured on the substitute hull is listed
      for reference'
    docs: docs/submarine.md#substitute-hull-and-coefficients
    evidence: 'Drurey 1975 thesis Figs III-18 to III-20 (curves lost): the figure is lost;
      only its caption and axis ticks survive in the OCR, and the text gives no number'
- id: submarine.s10.stern_planes_in_turn
  statement: 'In a turn the submarine settles in the stern: positive stern planes are needed'
  source:
    docs: docs/submarine.md#scenarios
    section: Drurey 1975 thesis L1570-1581, Figs III-21 to III-24
  scenario: submarine_s10_depth_keeping_turn
  measure:
    extractor: mean_over
    args:
      topic: actuators
      field: surfaces.stern_planes
      start: 10.0
      end: 50.0
    unit: deg
  expected: null
  tolerance:
    min: 0 deg
  reason: 'mean over the turn (10 to 50 s of the 0 to 50 s rudder step): positive'
- id: submarine.s10.fairwater_planes_in_turn
  statement: 'In a turn the submarine settles in the stern: positive fairwater planes are
    needed'
  source:
    docs: docs/submarine.md#scenarios
    section: Drurey 1975 thesis L1570-1581, Figs III-21 to III-24
  scenario: submarine_s10_depth_keeping_turn
  measure:
    extractor: mean_over
    args:
      topic: actuators
      field: surfaces.fairwater_planes
      start: 10.0
      end: 50.0
    unit: deg
  expected: null
  tolerance:
    min: 0 deg
  reason: 'mean over the turn (10 to 50 s of the 0 to 50 s rudder step): positive'
  cause:
    kind: substitute
    substitute: the NPS AUV II set scaled to 150 ft (the thesis's boat and coefficients
      are lost)
    docs: docs/submarine.md#known-limits
    evidence: 'in the turn the fairwater planes move +2.34 deg, from the -5.07 deg the
      light boat holds in straight flight (S9) to a mean of -2.73 deg over 10-50 s: the
      boat settles in the stern as the thesis says, but on this hull by less than the
      light boat''s offset'
- id: submarine.s11.fairwater_shift
  statement: 16,000 lb of ballast shifts the steady fairwater angle by about 2.5 deg at 15
    kn (about 6,400 lb per degree)
  source:
    docs: docs/submarine.md#scenarios
    section: Drurey 1975 thesis L1583-1600, Figs III-25 to III-27
  scenario: submarine_s11_ballast_under_autopilot
  measure:
    key: steady_fairwater_planes_deg
    unit: deg
    minus:
      scenario: submarine_s9_depth_keeping
      key: steady_fairwater_planes_deg
  expected: 2.5 deg
  tolerance:
    rel: 0.5
  reason: 'the hull is a substitute (NPS AUV II coefficients scaled to 150 ft, the thesis''s
    boat being lost): only the order of magnitude can carry over, a factor of 2 (-50 % / +100
    %)'
- id: submarine.s12.zero_crossings
  statement: 'Fig IV-2: with ballast pumped into the auxiliary tank, the vertical-velocity
    error crossed zero when the fairwater angle crossed zero'
  source:
    docs: docs/submarine.md#automatic-trim
    section: Drurey 1975 thesis L2348-2375
  scenario: submarine_s12_model_comparison_weight
  measure:
    extractor: zero_crossing_lag
    args:
      a:
        topic: trim/status
        field: heave_velocity_error
      b:
        topic: actuators
        field: surfaces.fairwater_planes
    unit: s
  expected: 0 s
  tolerance:
    abs: 10 s
  reason: 'time between the two first zero crossings; the trim law low-pass filters its errors
    (5 s) and the figure''s axis is 50 s per inch: 10 s'
  cause:
    kind: substitute
    substitute: the NPS AUV II set scaled to 150 ft (the thesis's boat and coefficients
      are lost)
    docs: docs/submarine.md#substitute-hull-and-coefficients
    evidence: 'the model comparison''s e_w crosses zero with the weight: the boat is at
      trim weight at 127.6 s (17,007 lb at 8,000 lb/min), its unfiltered e_w (a 10 s mean)
      crosses at about 129 s, and the 5 s error filter moves that to 133.3 s; the fairwater
      planes of the drurey1975 autopilot on this hull cross zero earlier, at 116.8 s,
      while the boat is still 1,440 lb light'
- id: submarine.s13.zero_crossings
  statement: 'Fig IV-3: with ballast moved from the after to the forward trim tank, the rotational-velocity
    error crossed zero when the stern-plane angle crossed zero'
  source:
    docs: docs/submarine.md#automatic-trim
    section: Drurey 1975 thesis L2348-2375
  scenario: submarine_s13_model_comparison_trim
  measure:
    extractor: zero_crossing_lag
    args:
      a:
        topic: trim/status
        field: pitch_rate_error
      b:
        topic: actuators
        field: surfaces.stern_planes
    unit: s
  expected: 0 s
  tolerance:
    abs: 10 s
  reason: 'time between the two first zero crossings; the trim law low-pass filters its errors
    (5 s) and the figure''s axis is 50 s per inch: 10 s'
- id: submarine.s14.peak_time
  statement: 'In a turn the trim model reads the squat as a weight error: the vertical-velocity
    error peaks at about 70 s'
  source:
    docs: docs/submarine.md#automatic-trim
    section: Drurey 1975 thesis L2392-2415, Fig IV-4
  scenario: submarine_s14_turn_depth_change
  measure:
    extractor: time_of_peak
    args:
      topic: trim/status
      field: heave_velocity_error
      start: 0.0
      end: 100.0
    unit: s
  expected: 70 s
  tolerance:
    abs: 10 s
  reason: 'largest |e_w| before the depth order at 100 s; read off a time axis of 50 s per
    inch: 10 s'
  cause:
    kind: substitute
    substitute: the NPS AUV II set scaled to 150 ft (the thesis's boat and coefficients
      are lost)
    docs: docs/submarine.md#substitute-hull-and-coefficients
    evidence: on this hull the heave-velocity error of the turn grows while the rudder
      is held (0-50 s) and peaks at 50.8 s, as the rudder returns; the thesis's boat peaked
      about 20 s later
- id: submarine.s15.auxiliary_run
  statement: 'Automatic trim (dead zone 0.08 ft/s): the pump runs from the auxiliary tank
    for 79 s'
  source:
    docs: docs/submarine.md#minimum-run-time-of-a-line-up
    section: Drurey 1975 thesis L2417-2437, Figs IV-9 to IV-11
  scenario: submarine_s15_automatic_trim_dz008
  measure:
    key: pump_time_by_lineup_s.auxiliary to sea
    unit: s
    default: 0.0
  expected: 79 s
  tolerance:
    rel: 0.1
  reason: the out-of-trim start is reconstructed (its page is lost) to give about this sequence;
    a 10 % miss means the reconstruction no longer holds
  cause:
    kind: substitute
    substitute: the NPS AUV II set scaled to 150 ft (the thesis's boat and coefficients
      are lost), with the out-of-trim start reconstructed from its sensitivities (the
      page is lost)
    docs: docs/submarine.md#why-the-planes-stay-off-zero-at-the-end-of-s15-and-s16
    evidence: 'the first auxiliary run is 77.6 s against the thesis''s 79 s; a second
      one of 23.0 s follows, because on this hull a weight error reaches both dead-zone
      edges together (e_q/e_w = -0.0098 rad/ft, the dead zones'' ratio 0.01) and the end
      of the run alternates between the auxiliary and trim line-ups: 100.6 s in all'
- id: submarine.s15.trim_runs
  statement: 'Automatic trim (dead zone 0.08 ft/s): then two trim runs of 20 s (40 s in all)'
  source:
    docs: docs/submarine.md#minimum-run-time-of-a-line-up
    section: Drurey 1975 thesis L2426-2437
  scenario: submarine_s15_automatic_trim_dz008
  measure:
    key: pump_time_by_lineup_s.forward to after trim
    unit: s
    default: 0.0
    plus:
      key: pump_time_by_lineup_s.after to forward trim
      default: 0.0
  expected: 40 s
  tolerance:
    rel: 0.1
  reason: the out-of-trim start is reconstructed (its page is lost) to give about this sequence;
    a 10 % miss means the reconstruction no longer holds
- id: submarine.s15.runs
  statement: 'Automatic trim (dead zone 0.08 ft/s): three pump runs (79, 20 and 20 s)'
  source:
    docs: docs/submarine.md#minimum-run-time-of-a-line-up
    section: Drurey 1975 thesis L2426-2437
  scenario: submarine_s15_automatic_trim_dz008
  measure:
    key: pump_runs
    unit: '1'
  expected: 3 1
  tolerance:
    abs: 0
  reason: 'a count: exact'
  cause:
    kind: substitute
    substitute: the NPS AUV II set scaled to 150 ft (the thesis's boat and coefficients
      are lost), with the out-of-trim start reconstructed from its sensitivities (the
      page is lost)
    docs: docs/submarine.md#why-the-planes-stay-off-zero-at-the-end-of-s15-and-s16
    evidence: 'four runs, 20.0 s trim, 77.6 s auxiliary, 20.0 s trim, 23.0 s auxiliary,
      where the thesis has three (79, 20, 20 s): the extra auxiliary run comes from the
      substitute hull''s dead-zone box (e_q/e_w = -0.0098 rad/ft against the dead zones''
      0.01), the opening trim run from e_q leaving its dead zone 10.6 s before the filtered
      e_w (docs/submarine.md#minimum-run-time-of-a-line-up)'
- id: submarine.s16.response
  statement: 'Automatic trim with the 0.04 ft/s dead zone: tank levels, planes, pitch and
    depth'
  source:
    docs: docs/submarine.md#automatic-trim
    section: Drurey 1975 thesis L2439-2450, Figs IV-12 to IV-16 (curves lost)
  scenario: submarine_s16_automatic_trim_dz004
  measure:
    key: pump_time_s
    unit: s
  expected: null
  lost: true
  reason: the figure is lost (only its caption and axis ticks survive in the OCR); the measured
    value is shown for reference
  cause:
    kind: substitute
    substitute: 'no published figure: the value measured on the substitute hull is listed
      for reference'
    docs: docs/submarine.md#substitute-hull-and-coefficients
    evidence: 'Drurey 1975 thesis L2439-2450, Figs IV-12 to IV-16 (curves lost): the figure
      is lost; only its caption and axis ticks survive in the OCR, and the text gives
      no number'
- id: submarine.s17.no_pumping
  statement: In trim, a 20 ft depth change with the trim controller on starts no pumping
  source:
    docs: docs/submarine.md#automatic-trim
    section: Drurey 1975 thesis L2452-2456
  scenario: submarine_s17_depth_change_in_trim
  measure:
    key: pump_runs
    unit: '1'
  expected: 0 1
  tolerance:
    abs: 0
  reason: 'a count: exact'
- id: submarine.s18.ordered_heavy
  statement: 'Ordered 5000 lb heavy from 2500 lb light: the pump floods the auxiliary tank
    until the boat is out of trim by the order (7500 lb)'
  source:
    docs: docs/submarine.md#automatic-trim
    section: Drurey 1975 thesis L2458-2477
  scenario: submarine_s18_ordered_heavy
  measure:
    key: tank_auxiliary_final_lb
    unit: lb
    minus:
      key: tank_auxiliary_initial_lb
  expected: 7500 lb
  tolerance:
    abs: 1500 lb
  reason: the 0.02 ft/s dead zone of the ordered-weight mode stops the pump anywhere within
    +-0.02 / 4.38e-6 = +-4,570 lb on this hull (docs/submarine.md#automatic-trim); 1,500 lb,
    a third of that, for "worked nicely"
  cause:
    kind: substitute
    substitute: the NPS AUV II set scaled to 150 ft (the thesis's boat and coefficients
      are lost)
    docs: docs/submarine.md#why-the-planes-stay-off-zero-at-the-end-of-s15-and-s16
    evidence: 'the pump stops once e_w is inside the ordered-weight mode''s 0.02 ft/s
      dead zone, which on this hull spans +-4,570 lb (0.02 ft/s over 4.38e-6 ft/s per
      lb): it stops 3,847 lb into the order, 3,653 lb short of 7,500 lb and inside that
      span'
