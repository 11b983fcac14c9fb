horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.496436
  endstop_contacts: 0
  guard_share: 0.001786
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.649446
  endstop_contacts: 0
  guard_share: 0.011762
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.535633
  endstop_contacts: 0
  guard_share: 0.00519
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.496436
  endstop_contacts: 0
  guard_share: 0.001786
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.496436
  endstop_contacts: 0
  guard_share: 2.4e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.733582
  endstop_contacts: 0
  guard_share: 0.012095
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.629133
  endstop_contacts: 0
  guard_share: 0.00631
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.521388
  endstop_contacts: 0
  guard_share: 0.001762
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.496088
  endstop_contacts: 0
  guard_share: 0.000667
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.789346
  endstop_contacts: 0
  guard_share: 0.012143
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.68292
  endstop_contacts: 0
  guard_share: 0.006762
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.590125
  endstop_contacts: 0
  guard_share: 0.003476
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.530397
  endstop_contacts: 0
  guard_share: 0.001524
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.875479
  endstop_contacts: 0
  guard_share: 0.016167
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.789426
  endstop_contacts: 0
  guard_share: 0.01031
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.708084
  endstop_contacts: 0
  guard_share: 0.006881
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.634145
  endstop_contacts: 0
  guard_share: 0.004095
  admissible: true
