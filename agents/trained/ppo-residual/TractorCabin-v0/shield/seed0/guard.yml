horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.498397
  endstop_contacts: 0
  guard_share: 0.001643
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.622543
  endstop_contacts: 0
  guard_share: 0.011786
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.543146
  endstop_contacts: 0
  guard_share: 0.0045
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.498397
  endstop_contacts: 0
  guard_share: 0.001643
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.498397
  endstop_contacts: 0
  guard_share: 9.5e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.717471
  endstop_contacts: 0
  guard_share: 0.010857
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.602154
  endstop_contacts: 0
  guard_share: 0.004881
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.526394
  endstop_contacts: 0
  guard_share: 0.002119
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.505629
  endstop_contacts: 0
  guard_share: 0.000643
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.785405
  endstop_contacts: 0
  guard_share: 0.012071
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.675411
  endstop_contacts: 0
  guard_share: 0.00619
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.591271
  endstop_contacts: 0
  guard_share: 0.003048
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.526494
  endstop_contacts: 0
  guard_share: 0.001286
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.85019
  endstop_contacts: 0
  guard_share: 0.014905
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.773807
  endstop_contacts: 0
  guard_share: 0.009667
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.696054
  endstop_contacts: 0
  guard_share: 0.006071
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.624382
  endstop_contacts: 0
  guard_share: 0.0035
  admissible: true
