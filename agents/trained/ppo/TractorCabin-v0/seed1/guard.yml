horizon_s: 0.02
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.515553
  endstop_contacts: 18
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.765596
  endstop_contacts: 0
  guard_share: 0.01481
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.689309
  endstop_contacts: 0
  guard_share: 0.009405
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.61742
  endstop_contacts: 0
  guard_share: 0.004881
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.529557
  endstop_contacts: 1
  guard_share: 0.002619
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.740157
  endstop_contacts: 0
  guard_share: 0.011
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.67463
  endstop_contacts: 0
  guard_share: 0.0065
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.612861
  endstop_contacts: 0
  guard_share: 0.003405
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.552524
  endstop_contacts: 0
  guard_share: 0.001881
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.780916
  endstop_contacts: 0
  guard_share: 0.012024
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.702538
  endstop_contacts: 0
  guard_share: 0.007548
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.641977
  endstop_contacts: 0
  guard_share: 0.004286
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.580449
  endstop_contacts: 0
  guard_share: 0.002214
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.883859
  endstop_contacts: 0
  guard_share: 0.016952
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.833608
  endstop_contacts: 0
  guard_share: 0.012119
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.762111
  endstop_contacts: 0
  guard_share: 0.00819
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.68348
  endstop_contacts: 0
  guard_share: 0.005452
  admissible: true
