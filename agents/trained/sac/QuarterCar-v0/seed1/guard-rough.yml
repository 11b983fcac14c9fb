horizon_s: 0.05
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.704236
  endstop_contacts: 45
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.005279
  endstop_contacts: 23
  guard_share: 0.040756
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.92186
  endstop_contacts: 23
  guard_share: 0.025578
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.792144
  endstop_contacts: 31
  guard_share: 0.013067
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.75107
  endstop_contacts: 41
  guard_share: 0.007578
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.087545
  endstop_contacts: 20
  guard_share: 0.053333
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.993993
  endstop_contacts: 21
  guard_share: 0.035222
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.868254
  endstop_contacts: 25
  guard_share: 0.020311
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.790886
  endstop_contacts: 26
  guard_share: 0.012289
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.181786
  endstop_contacts: 18
  guard_share: 0.0694
  admissible: false
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.08258
  endstop_contacts: 19
  guard_share: 0.047378
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.967671
  endstop_contacts: 20
  guard_share: 0.031156
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.844748
  endstop_contacts: 21
  guard_share: 0.019311
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.429928
  endstop_contacts: 13
  guard_share: 0.107822
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.298276
  endstop_contacts: 14
  guard_share: 0.077867
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.181619
  endstop_contacts: 14
  guard_share: 0.057689
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.047659
  endstop_contacts: 15
  guard_share: 0.041467
  admissible: true
