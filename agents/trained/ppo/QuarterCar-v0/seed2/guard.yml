horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.734246
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.861329
  endstop_contacts: 0
  guard_share: 0.008378
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.795687
  endstop_contacts: 0
  guard_share: 0.003289
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.740416
  endstop_contacts: 0
  guard_share: 0.000622
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.735812
  endstop_contacts: 0
  guard_share: 0.000156
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.89428
  endstop_contacts: 0
  guard_share: 0.011444
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.82504
  endstop_contacts: 0
  guard_share: 0.004978
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.746681
  endstop_contacts: 0
  guard_share: 0.001044
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.740322
  endstop_contacts: 0
  guard_share: 0.000467
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.934086
  endstop_contacts: 0
  guard_share: 0.017044
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.871856
  endstop_contacts: 0
  guard_share: 0.008756
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.775729
  endstop_contacts: 0
  guard_share: 0.0028
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.750002
  endstop_contacts: 0
  guard_share: 0.001133
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.081257
  endstop_contacts: 0
  guard_share: 0.035089
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.991184
  endstop_contacts: 0
  guard_share: 0.021289
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.909814
  endstop_contacts: 0
  guard_share: 0.011889
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.80146
  endstop_contacts: 0
  guard_share: 0.005267
  admissible: true
