horizon_s: 0.03
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.450735
  endstop_contacts: 2
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.463705
  endstop_contacts: 1
  guard_share: 0.006228
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.457596
  endstop_contacts: 1
  guard_share: 0.003039
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.453411
  endstop_contacts: 1
  guard_share: 0.001811
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.451371
  endstop_contacts: 1
  guard_share: 0.000417
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.468811
  endstop_contacts: 0
  guard_share: 0.008633
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.46539
  endstop_contacts: 0
  guard_share: 0.005039
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.45902
  endstop_contacts: 1
  guard_share: 0.002906
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.453947
  endstop_contacts: 1
  guard_share: 0.001067
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.480617
  endstop_contacts: 0
  guard_share: 0.012561
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.468145
  endstop_contacts: 0
  guard_share: 0.007506
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.46622
  endstop_contacts: 0
  guard_share: 0.00455
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.460802
  endstop_contacts: 0
  guard_share: 0.002433
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.504496
  endstop_contacts: 0
  guard_share: 0.023633
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.492417
  endstop_contacts: 0
  guard_share: 0.015411
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.479168
  endstop_contacts: 0
  guard_share: 0.010256
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.474212
  endstop_contacts: 0
  guard_share: 0.006894
  admissible: true
