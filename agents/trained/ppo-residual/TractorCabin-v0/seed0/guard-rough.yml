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
  mean_a_w: 1.807502
  endstop_contacts: 0
  guard_share: 0.032643
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.708335
  endstop_contacts: 0
  guard_share: 0.02381
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.627137
  endstop_contacts: 0
  guard_share: 0.01769
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.532861
  endstop_contacts: 4
  guard_share: 0.012524
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.918668
  endstop_contacts: 0
  guard_share: 0.022429
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.825304
  endstop_contacts: 0
  guard_share: 0.017214
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.734976
  endstop_contacts: 0
  guard_share: 0.012262
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.643878
  endstop_contacts: 0
  guard_share: 0.009476
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.000456
  endstop_contacts: 0
  guard_share: 0.01869
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.915662
  endstop_contacts: 0
  guard_share: 0.014905
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.841481
  endstop_contacts: 0
  guard_share: 0.011095
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.752292
  endstop_contacts: 0
  guard_share: 0.008
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.107255
  endstop_contacts: 0
  guard_share: 0.020095
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.048221
  endstop_contacts: 0
  guard_share: 0.015762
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
