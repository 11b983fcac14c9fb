horizon_s: 0.02
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.6161
  endstop_contacts: 111
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.624539
  endstop_contacts: 109
  guard_share: 0.016459
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.621934
  endstop_contacts: 109
  guard_share: 0.010904
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.620005
  endstop_contacts: 113
  guard_share: 0.007444
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.619372
  endstop_contacts: 115
  guard_share: 0.005393
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.627864
  endstop_contacts: 107
  guard_share: 0.020689
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.623814
  endstop_contacts: 110
  guard_share: 0.013711
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.621079
  endstop_contacts: 113
  guard_share: 0.009244
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.620173
  endstop_contacts: 112
  guard_share: 0.00683
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.633294
  endstop_contacts: 104
  guard_share: 0.026481
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.627112
  endstop_contacts: 107
  guard_share: 0.017748
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.622749
  endstop_contacts: 108
  guard_share: 0.012074
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.62094
  endstop_contacts: 109
  guard_share: 0.008822
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.646613
  endstop_contacts: 105
  guard_share: 0.042985
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.63697
  endstop_contacts: 103
  guard_share: 0.029933
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.631044
  endstop_contacts: 103
  guard_share: 0.021296
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.62698
  endstop_contacts: 107
  guard_share: 0.015133
  admissible: true
