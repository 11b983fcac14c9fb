horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.930018
  endstop_contacts: 23
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.975007
  endstop_contacts: 11
  guard_share: 0.014689
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.957487
  endstop_contacts: 15
  guard_share: 0.007622
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.940723
  endstop_contacts: 15
  guard_share: 0.003528
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.935176
  endstop_contacts: 17
  guard_share: 0.001672
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.997188
  endstop_contacts: 9
  guard_share: 0.0228
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.975185
  endstop_contacts: 9
  guard_share: 0.013144
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.953061
  endstop_contacts: 11
  guard_share: 0.007244
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.943028
  endstop_contacts: 13
  guard_share: 0.003778
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.023952
  endstop_contacts: 7
  guard_share: 0.033989
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.000219
  endstop_contacts: 7
  guard_share: 0.021394
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.973342
  endstop_contacts: 7
  guard_share: 0.0129
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.958088
  endstop_contacts: 10
  guard_share: 0.007833
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.09086
  endstop_contacts: 7
  guard_share: 0.061339
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.05899
  endstop_contacts: 6
  guard_share: 0.0429
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.026265
  endstop_contacts: 7
  guard_share: 0.030089
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.000777
  endstop_contacts: 6
  guard_share: 0.021067
  admissible: true
