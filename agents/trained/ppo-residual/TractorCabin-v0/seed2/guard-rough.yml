horizon_s: 0.01
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 2.323214
  endstop_contacts: 237
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.829679
  endstop_contacts: 0
  guard_share: 0.036286
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.764568
  endstop_contacts: 0
  guard_share: 0.02969
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.684366
  endstop_contacts: 0
  guard_share: 0.021381
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.605469
  endstop_contacts: 12
  guard_share: 0.016667
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.926592
  endstop_contacts: 0
  guard_share: 0.026357
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.852966
  endstop_contacts: 0
  guard_share: 0.019762
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.76827
  endstop_contacts: 0
  guard_share: 0.015214
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.718234
  endstop_contacts: 0
  guard_share: 0.012286
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.996011
  endstop_contacts: 0
  guard_share: 0.021119
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.934213
  endstop_contacts: 0
  guard_share: 0.016833
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.85537
  endstop_contacts: 0
  guard_share: 0.012929
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.782484
  endstop_contacts: 0
  guard_share: 0.009929
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.106417
  endstop_contacts: 0
  guard_share: 0.023643
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.034712
  endstop_contacts: 0
  guard_share: 0.017952
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.982603
  endstop_contacts: 0
  guard_share: 0.013929
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.920782
  endstop_contacts: 0
  guard_share: 0.011476
  admissible: true
