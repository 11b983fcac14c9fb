horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.917416
  endstop_contacts: 7
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.961103
  endstop_contacts: 0
  guard_share: 0.008022
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.94575
  endstop_contacts: 0
  guard_share: 0.004933
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.935054
  endstop_contacts: 0
  guard_share: 0.003089
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.92424
  endstop_contacts: 0
  guard_share: 0.002022
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.990607
  endstop_contacts: 0
  guard_share: 0.011311
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.964003
  endstop_contacts: 0
  guard_share: 0.006533
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.950998
  endstop_contacts: 0
  guard_share: 0.004422
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.934719
  endstop_contacts: 0
  guard_share: 0.002889
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.016198
  endstop_contacts: 0
  guard_share: 0.016089
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.99221
  endstop_contacts: 0
  guard_share: 0.01
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.971979
  endstop_contacts: 0
  guard_share: 0.006356
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.94945
  endstop_contacts: 0
  guard_share: 0.004111
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.098084
  endstop_contacts: 0
  guard_share: 0.029089
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.050518
  endstop_contacts: 0
  guard_share: 0.019044
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.018877
  endstop_contacts: 0
  guard_share: 0.012889
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.992182
  endstop_contacts: 0
  guard_share: 0.009089
  admissible: true
