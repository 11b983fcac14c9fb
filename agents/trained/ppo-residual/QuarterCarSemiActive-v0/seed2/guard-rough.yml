horizon_s: 0.03
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.756728
  endstop_contacts: 88
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.935911
  endstop_contacts: 20
  guard_share: 0.035956
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.871075
  endstop_contacts: 24
  guard_share: 0.025067
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.829406
  endstop_contacts: 33
  guard_share: 0.017111
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.79673
  endstop_contacts: 46
  guard_share: 0.011822
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.058426
  endstop_contacts: 9
  guard_share: 0.048156
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.97823
  endstop_contacts: 12
  guard_share: 0.0352
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.919344
  endstop_contacts: 19
  guard_share: 0.024178
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.879761
  endstop_contacts: 28
  guard_share: 0.017956
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.177588
  endstop_contacts: 5
  guard_share: 0.060911
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.087876
  endstop_contacts: 7
  guard_share: 0.045333
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 2.024806
  endstop_contacts: 13
  guard_share: 0.034133
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.965857
  endstop_contacts: 16
  guard_share: 0.025756
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.373219
  endstop_contacts: 2
  guard_share: 0.088622
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.279614
  endstop_contacts: 2
  guard_share: 0.069
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.195203
  endstop_contacts: 5
  guard_share: 0.054911
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.135814
  endstop_contacts: 9
  guard_share: 0.043667
  admissible: true
