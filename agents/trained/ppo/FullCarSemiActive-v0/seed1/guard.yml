horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.505317
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.511372
  endstop_contacts: 0
  guard_share: 0.004344
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.506258
  endstop_contacts: 0
  guard_share: 0.001644
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.505213
  endstop_contacts: 0
  guard_share: 0.000556
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.505227
  endstop_contacts: 0
  guard_share: 3.3e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.518883
  endstop_contacts: 0
  guard_share: 0.006239
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.5109
  endstop_contacts: 0
  guard_share: 0.002822
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.507143
  endstop_contacts: 0
  guard_share: 0.001189
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.505503
  endstop_contacts: 0
  guard_share: 0.000217
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.530153
  endstop_contacts: 0
  guard_share: 0.009794
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.518619
  endstop_contacts: 0
  guard_share: 0.004944
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.512126
  endstop_contacts: 0
  guard_share: 0.002344
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.507853
  endstop_contacts: 0
  guard_share: 0.000878
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.555384
  endstop_contacts: 0
  guard_share: 0.019989
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.540151
  endstop_contacts: 0
  guard_share: 0.012206
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.528643
  endstop_contacts: 0
  guard_share: 0.007206
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.519991
  endstop_contacts: 0
  guard_share: 0.003956
  admissible: true
