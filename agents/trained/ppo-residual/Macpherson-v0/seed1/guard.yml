horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.641253
  endstop_contacts: 103
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.648081
  endstop_contacts: 110
  guard_share: 0.014696
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.645836
  endstop_contacts: 107
  guard_share: 0.009585
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.644806
  endstop_contacts: 111
  guard_share: 0.006741
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.644587
  endstop_contacts: 107
  guard_share: 0.005022
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.651736
  endstop_contacts: 107
  guard_share: 0.01883
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.648206
  endstop_contacts: 105
  guard_share: 0.012304
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.645856
  endstop_contacts: 111
  guard_share: 0.008593
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.644664
  endstop_contacts: 107
  guard_share: 0.006267
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.657521
  endstop_contacts: 108
  guard_share: 0.024941
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.650807
  endstop_contacts: 108
  guard_share: 0.016044
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.647874
  endstop_contacts: 108
  guard_share: 0.011185
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.646006
  endstop_contacts: 105
  guard_share: 0.008348
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.670199
  endstop_contacts: 102
  guard_share: 0.041319
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.661032
  endstop_contacts: 100
  guard_share: 0.028289
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.655834
  endstop_contacts: 102
  guard_share: 0.019904
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.651271
  endstop_contacts: 107
  guard_share: 0.014148
  admissible: true
