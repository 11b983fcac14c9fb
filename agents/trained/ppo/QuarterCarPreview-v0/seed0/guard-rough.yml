horizon_s: 0.02
margin: 0.6
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.826836
  endstop_contacts: 51
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.019371
  endstop_contacts: 21
  guard_share: 0.0318
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.973026
  endstop_contacts: 24
  guard_share: 0.020067
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.92893
  endstop_contacts: 28
  guard_share: 0.012756
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.887554
  endstop_contacts: 30
  guard_share: 0.007244
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.094974
  endstop_contacts: 16
  guard_share: 0.044444
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.032158
  endstop_contacts: 19
  guard_share: 0.028689
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.970185
  endstop_contacts: 20
  guard_share: 0.018333
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.914592
  endstop_contacts: 26
  guard_share: 0.011333
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.195695
  endstop_contacts: 16
  guard_share: 0.060244
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.100046
  endstop_contacts: 17
  guard_share: 0.040822
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 2.039018
  endstop_contacts: 21
  guard_share: 0.027622
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.968666
  endstop_contacts: 21
  guard_share: 0.018067
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.415973
  endstop_contacts: 14
  guard_share: 0.095267
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.296495
  endstop_contacts: 14
  guard_share: 0.0696
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.200369
  endstop_contacts: 12
  guard_share: 0.051022
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.112231
  endstop_contacts: 15
  guard_share: 0.037467
  admissible: true
