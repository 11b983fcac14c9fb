horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.572808
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.673221
  endstop_contacts: 0
  guard_share: 0.005786
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.614816
  endstop_contacts: 0
  guard_share: 0.002524
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.583352
  endstop_contacts: 0
  guard_share: 0.000429
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.57595
  endstop_contacts: 0
  guard_share: 0.000119
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.737472
  endstop_contacts: 0
  guard_share: 0.005095
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.66724
  endstop_contacts: 0
  guard_share: 0.00269
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.608358
  endstop_contacts: 0
  guard_share: 0.000857
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.580888
  endstop_contacts: 0
  guard_share: 0.000143
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.787967
  endstop_contacts: 0
  guard_share: 0.005119
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.720436
  endstop_contacts: 0
  guard_share: 0.003
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.660247
  endstop_contacts: 0
  guard_share: 0.001619
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.604425
  endstop_contacts: 0
  guard_share: 0.000429
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.875522
  endstop_contacts: 0
  guard_share: 0.006381
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.815691
  endstop_contacts: 0
  guard_share: 0.004405
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.76106
  endstop_contacts: 0
  guard_share: 0.003
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.692454
  endstop_contacts: 0
  guard_share: 0.001571
  admissible: true
