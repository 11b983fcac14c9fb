horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.416207
  endstop_contacts: 1
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.423679
  endstop_contacts: 0
  guard_share: 0.002067
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.418435
  endstop_contacts: 0
  guard_share: 0.00065
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.416617
  endstop_contacts: 0
  guard_share: 0.000128
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.416275
  endstop_contacts: 0
  guard_share: 3.9e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.428917
  endstop_contacts: 0
  guard_share: 0.003494
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.421185
  endstop_contacts: 0
  guard_share: 0.001172
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.417422
  endstop_contacts: 0
  guard_share: 0.000256
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.416703
  endstop_contacts: 0
  guard_share: 8.9e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.440646
  endstop_contacts: 0
  guard_share: 0.006211
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.427036
  endstop_contacts: 0
  guard_share: 0.002406
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.420181
  endstop_contacts: 0
  guard_share: 0.000733
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.417627
  endstop_contacts: 0
  guard_share: 0.00025
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.475897
  endstop_contacts: 0
  guard_share: 0.016222
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.452155
  endstop_contacts: 0
  guard_share: 0.008378
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.43587
  endstop_contacts: 0
  guard_share: 0.004083
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.426923
  endstop_contacts: 0
  guard_share: 0.001822
  admissible: true
