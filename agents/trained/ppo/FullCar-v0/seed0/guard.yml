horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.489946
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.499629
  endstop_contacts: 0
  guard_share: 0.000989
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.494993
  endstop_contacts: 0
  guard_share: 0.000367
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.491001
  endstop_contacts: 0
  guard_share: 7.2e-05
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.489946
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.502786
  endstop_contacts: 0
  guard_share: 0.00165
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.496763
  endstop_contacts: 0
  guard_share: 0.000611
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.49183
  endstop_contacts: 0
  guard_share: 0.000167
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.490064
  endstop_contacts: 0
  guard_share: 1.1e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.509069
  endstop_contacts: 0
  guard_share: 0.003206
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.499322
  endstop_contacts: 0
  guard_share: 0.001139
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.494113
  endstop_contacts: 0
  guard_share: 0.000322
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.49043
  endstop_contacts: 0
  guard_share: 4.4e-05
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.536805
  endstop_contacts: 0
  guard_share: 0.010128
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.516835
  endstop_contacts: 0
  guard_share: 0.004744
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.505279
  endstop_contacts: 0
  guard_share: 0.002117
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.497021
  endstop_contacts: 0
  guard_share: 0.000906
  admissible: true
