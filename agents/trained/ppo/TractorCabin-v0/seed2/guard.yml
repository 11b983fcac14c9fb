horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.696697
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.713295
  endstop_contacts: 0
  guard_share: 0.002167
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.704797
  endstop_contacts: 0
  guard_share: 0.000905
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.698434
  endstop_contacts: 0
  guard_share: 0.000214
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.697572
  endstop_contacts: 0
  guard_share: 4.8e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.721794
  endstop_contacts: 0
  guard_share: 0.002048
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.708639
  endstop_contacts: 0
  guard_share: 0.000786
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.700688
  endstop_contacts: 0
  guard_share: 0.000262
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.697858
  endstop_contacts: 0
  guard_share: 4.8e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.735086
  endstop_contacts: 0
  guard_share: 0.002595
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.712351
  endstop_contacts: 0
  guard_share: 0.000833
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.705312
  endstop_contacts: 0
  guard_share: 0.000381
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.699643
  endstop_contacts: 0
  guard_share: 0.000119
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.792619
  endstop_contacts: 0
  guard_share: 0.006405
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.737394
  endstop_contacts: 0
  guard_share: 0.002238
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.716586
  endstop_contacts: 0
  guard_share: 0.000857
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.706968
  endstop_contacts: 0
  guard_share: 0.000357
  admissible: true
