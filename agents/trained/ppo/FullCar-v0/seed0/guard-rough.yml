horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.9988
  endstop_contacts: 35
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.031079
  endstop_contacts: 16
  guard_share: 0.013256
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.016738
  endstop_contacts: 16
  guard_share: 0.0069
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.007113
  endstop_contacts: 18
  guard_share: 0.003428
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.001766
  endstop_contacts: 20
  guard_share: 0.001489
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.052735
  endstop_contacts: 12
  guard_share: 0.021056
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.0327
  endstop_contacts: 12
  guard_share: 0.012133
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.018193
  endstop_contacts: 15
  guard_share: 0.006833
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.008847
  endstop_contacts: 16
  guard_share: 0.003544
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.081197
  endstop_contacts: 11
  guard_share: 0.032506
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.056539
  endstop_contacts: 9
  guard_share: 0.019733
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.03701
  endstop_contacts: 11
  guard_share: 0.012011
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.022412
  endstop_contacts: 17
  guard_share: 0.007189
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.151021
  endstop_contacts: 8
  guard_share: 0.060233
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.115484
  endstop_contacts: 7
  guard_share: 0.041572
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.089401
  endstop_contacts: 8
  guard_share: 0.029194
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.065665
  endstop_contacts: 11
  guard_share: 0.02025
  admissible: true
