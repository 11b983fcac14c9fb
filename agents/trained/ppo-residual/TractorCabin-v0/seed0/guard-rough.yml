horizon_s: 0.01
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 2.054223
  endstop_contacts: 221
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.813595
  endstop_contacts: 0
  guard_share: 0.03269
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.707687
  endstop_contacts: 0
  guard_share: 0.023786
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.626708
  endstop_contacts: 0
  guard_share: 0.017548
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.532859
  endstop_contacts: 4
  guard_share: 0.012571
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.917431
  endstop_contacts: 0
  guard_share: 0.022667
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.825321
  endstop_contacts: 0
  guard_share: 0.017071
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.734904
  endstop_contacts: 0
  guard_share: 0.012286
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.643887
  endstop_contacts: 0
  guard_share: 0.009476
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.000503
  endstop_contacts: 0
  guard_share: 0.01869
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.91563
  endstop_contacts: 0
  guard_share: 0.014762
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.83838
  endstop_contacts: 0
  guard_share: 0.011143
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.752284
  endstop_contacts: 0
  guard_share: 0.008
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.107975
  endstop_contacts: 0
  guard_share: 0.020119
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.047901
  endstop_contacts: 0
  guard_share: 0.015714
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.974593
  endstop_contacts: 0
  guard_share: 0.012571
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.920628
  endstop_contacts: 0
  guard_share: 0.009976
  admissible: true
