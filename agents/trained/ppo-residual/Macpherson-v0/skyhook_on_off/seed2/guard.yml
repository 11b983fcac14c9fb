horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.733932
  endstop_contacts: 85
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.738322
  endstop_contacts: 82
  guard_share: 0.0138
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.736459
  endstop_contacts: 82
  guard_share: 0.008519
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.735616
  endstop_contacts: 80
  guard_share: 0.005104
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.735062
  endstop_contacts: 82
  guard_share: 0.00337
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.742365
  endstop_contacts: 81
  guard_share: 0.020044
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.73895
  endstop_contacts: 80
  guard_share: 0.012267
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.737035
  endstop_contacts: 78
  guard_share: 0.007704
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.73596
  endstop_contacts: 78
  guard_share: 0.005274
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.748026
  endstop_contacts: 86
  guard_share: 0.028333
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.744175
  endstop_contacts: 82
  guard_share: 0.018274
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.740266
  endstop_contacts: 82
  guard_share: 0.012044
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.738093
  endstop_contacts: 80
  guard_share: 0.008104
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.762919
  endstop_contacts: 86
  guard_share: 0.051015
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.756209
  endstop_contacts: 89
  guard_share: 0.036141
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.750039
  endstop_contacts: 85
  guard_share: 0.024696
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.746075
  endstop_contacts: 84
  guard_share: 0.017778
  admissible: true
