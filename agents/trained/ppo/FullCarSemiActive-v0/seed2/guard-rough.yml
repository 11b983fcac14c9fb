horizon_s: 0.03
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.9782
  endstop_contacts: 164
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.027795
  endstop_contacts: 28
  guard_share: 0.0265
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.006511
  endstop_contacts: 37
  guard_share: 0.016594
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.990097
  endstop_contacts: 43
  guard_share: 0.010278
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.983088
  endstop_contacts: 62
  guard_share: 0.006144
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.064274
  endstop_contacts: 20
  guard_share: 0.036372
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.03898
  endstop_contacts: 26
  guard_share: 0.024178
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.016335
  endstop_contacts: 37
  guard_share: 0.015578
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.00195
  endstop_contacts: 40
  guard_share: 0.010039
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.100722
  endstop_contacts: 12
  guard_share: 0.048411
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.074201
  endstop_contacts: 17
  guard_share: 0.033456
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.049387
  endstop_contacts: 23
  guard_share: 0.023261
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.030072
  endstop_contacts: 33
  guard_share: 0.015994
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.177609
  endstop_contacts: 6
  guard_share: 0.07825
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.145685
  endstop_contacts: 11
  guard_share: 0.058178
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.113824
  endstop_contacts: 7
  guard_share: 0.043578
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.088893
  endstop_contacts: 15
  guard_share: 0.03235
  admissible: true
