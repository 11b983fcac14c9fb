horizon_s: 0.02
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.859492
  endstop_contacts: 193
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.92657
  endstop_contacts: 18
  guard_share: 0.0263
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.90433
  endstop_contacts: 31
  guard_share: 0.017233
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.888026
  endstop_contacts: 41
  guard_share: 0.011061
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.878072
  endstop_contacts: 71
  guard_share: 0.00725
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.996464
  endstop_contacts: 10
  guard_share: 0.037311
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.955688
  endstop_contacts: 15
  guard_share: 0.025744
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.926152
  endstop_contacts: 21
  guard_share: 0.01775
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.91109
  endstop_contacts: 35
  guard_share: 0.012411
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.052836
  endstop_contacts: 4
  guard_share: 0.050061
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.012228
  endstop_contacts: 9
  guard_share: 0.036189
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.979743
  endstop_contacts: 14
  guard_share: 0.026611
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.958218
  endstop_contacts: 17
  guard_share: 0.019506
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.160207
  endstop_contacts: 2
  guard_share: 0.078083
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.115987
  endstop_contacts: 3
  guard_share: 0.059994
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.070244
  endstop_contacts: 5
  guard_share: 0.047156
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.04237
  endstop_contacts: 7
  guard_share: 0.036922
  admissible: true
