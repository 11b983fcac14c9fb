horizon_s: 0.01
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.955338
  endstop_contacts: 24
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.079533
  endstop_contacts: 14
  guard_share: 0.023222
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 2.007296
  endstop_contacts: 17
  guard_share: 0.012422
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.984925
  endstop_contacts: 14
  guard_share: 0.007089
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.97099
  endstop_contacts: 17
  guard_share: 0.003711
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.139326
  endstop_contacts: 14
  guard_share: 0.034444
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.051997
  endstop_contacts: 14
  guard_share: 0.019711
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 2.012267
  endstop_contacts: 15
  guard_share: 0.012222
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.991571
  endstop_contacts: 15
  guard_share: 0.007289
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.212587
  endstop_contacts: 14
  guard_share: 0.049133
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.117759
  endstop_contacts: 15
  guard_share: 0.030978
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 2.057203
  endstop_contacts: 14
  guard_share: 0.019444
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 2.027439
  endstop_contacts: 14
  guard_share: 0.012956
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.40006
  endstop_contacts: 11
  guard_share: 0.083689
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.300039
  endstop_contacts: 12
  guard_share: 0.059667
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.198542
  endstop_contacts: 12
  guard_share: 0.041644
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.131497
  endstop_contacts: 12
  guard_share: 0.029933
  admissible: true
