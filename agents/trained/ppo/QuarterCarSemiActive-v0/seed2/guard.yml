horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.913299
  endstop_contacts: 1
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.96037
  endstop_contacts: 0
  guard_share: 0.010978
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.941016
  endstop_contacts: 0
  guard_share: 0.007156
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.927505
  endstop_contacts: 0
  guard_share: 0.003289
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.916237
  endstop_contacts: 0
  guard_share: 0.001222
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.99578
  endstop_contacts: 0
  guard_share: 0.014533
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.96417
  endstop_contacts: 0
  guard_share: 0.009622
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.944789
  endstop_contacts: 0
  guard_share: 0.004911
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.929484
  endstop_contacts: 0
  guard_share: 0.002422
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.026261
  endstop_contacts: 0
  guard_share: 0.020178
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.994916
  endstop_contacts: 0
  guard_share: 0.013044
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.966366
  endstop_contacts: 0
  guard_share: 0.007511
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.946265
  endstop_contacts: 0
  guard_share: 0.004311
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.102105
  endstop_contacts: 0
  guard_share: 0.0346
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.066559
  endstop_contacts: 0
  guard_share: 0.024289
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.029651
  endstop_contacts: 0
  guard_share: 0.0164
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.000816
  endstop_contacts: 0
  guard_share: 0.010333
  admissible: true
