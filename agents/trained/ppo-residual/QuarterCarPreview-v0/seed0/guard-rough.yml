horizon_s: 0.01
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.288902
  endstop_contacts: 35
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.448284
  endstop_contacts: 15
  guard_share: 0.018022
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.375715
  endstop_contacts: 15
  guard_share: 0.010133
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.341408
  endstop_contacts: 16
  guard_share: 0.005711
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.320597
  endstop_contacts: 23
  guard_share: 0.003244
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.539473
  endstop_contacts: 10
  guard_share: 0.027689
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.426977
  endstop_contacts: 13
  guard_share: 0.0152
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.379683
  endstop_contacts: 15
  guard_share: 0.009222
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.345456
  endstop_contacts: 16
  guard_share: 0.0052
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.651295
  endstop_contacts: 8
  guard_share: 0.039822
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.507282
  endstop_contacts: 10
  guard_share: 0.023622
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.445702
  endstop_contacts: 10
  guard_share: 0.015467
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.390941
  endstop_contacts: 12
  guard_share: 0.009333
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.931895
  endstop_contacts: 5
  guard_share: 0.074
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.788749
  endstop_contacts: 4
  guard_share: 0.051333
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.636065
  endstop_contacts: 5
  guard_share: 0.035133
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.554
  endstop_contacts: 7
  guard_share: 0.024533
  admissible: true
