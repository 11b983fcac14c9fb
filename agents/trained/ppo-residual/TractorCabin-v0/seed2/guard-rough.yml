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
  mean_a_w: 1.82898
  endstop_contacts: 0
  guard_share: 0.036167
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.764578
  endstop_contacts: 0
  guard_share: 0.02969
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.681849
  endstop_contacts: 0
  guard_share: 0.021286
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.605479
  endstop_contacts: 12
  guard_share: 0.016667
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.921452
  endstop_contacts: 0
  guard_share: 0.026
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.853636
  endstop_contacts: 0
  guard_share: 0.019786
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.768156
  endstop_contacts: 0
  guard_share: 0.015238
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.718237
  endstop_contacts: 0
  guard_share: 0.01231
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.995032
  endstop_contacts: 0
  guard_share: 0.021214
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.932149
  endstop_contacts: 0
  guard_share: 0.016571
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.851876
  endstop_contacts: 0
  guard_share: 0.012738
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.782487
  endstop_contacts: 0
  guard_share: 0.009929
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.106452
  endstop_contacts: 0
  guard_share: 0.023405
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.036468
  endstop_contacts: 0
  guard_share: 0.018095
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.981736
  endstop_contacts: 0
  guard_share: 0.013976
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.920289
  endstop_contacts: 0
  guard_share: 0.011476
  admissible: true
