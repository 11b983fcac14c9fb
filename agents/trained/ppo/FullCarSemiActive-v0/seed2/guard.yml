horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.511134
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.51991
  endstop_contacts: 0
  guard_share: 0.003828
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.515793
  endstop_contacts: 0
  guard_share: 0.001944
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.512122
  endstop_contacts: 0
  guard_share: 0.001056
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.511189
  endstop_contacts: 0
  guard_share: 0.000522
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.52491
  endstop_contacts: 0
  guard_share: 0.005361
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.519745
  endstop_contacts: 0
  guard_share: 0.002667
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.514108
  endstop_contacts: 0
  guard_share: 0.001367
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.511591
  endstop_contacts: 0
  guard_share: 0.000683
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.534491
  endstop_contacts: 0
  guard_share: 0.008189
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.52575
  endstop_contacts: 0
  guard_share: 0.003978
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.518315
  endstop_contacts: 0
  guard_share: 0.00195
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.513346
  endstop_contacts: 0
  guard_share: 0.000956
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.55788
  endstop_contacts: 0
  guard_share: 0.017539
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.545356
  endstop_contacts: 0
  guard_share: 0.010261
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.534058
  endstop_contacts: 0
  guard_share: 0.005967
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.525125
  endstop_contacts: 0
  guard_share: 0.003256
  admissible: true
