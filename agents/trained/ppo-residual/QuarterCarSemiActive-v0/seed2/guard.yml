horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.886974
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.916143
  endstop_contacts: 0
  guard_share: 0.005311
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.8953
  endstop_contacts: 0
  guard_share: 0.002889
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.894848
  endstop_contacts: 0
  guard_share: 0.000956
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.889798
  endstop_contacts: 0
  guard_share: 0.000289
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.96128
  endstop_contacts: 0
  guard_share: 0.009911
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.923281
  endstop_contacts: 0
  guard_share: 0.005178
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.909502
  endstop_contacts: 0
  guard_share: 0.0024
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.896913
  endstop_contacts: 0
  guard_share: 0.000889
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.993586
  endstop_contacts: 0
  guard_share: 0.014333
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.957315
  endstop_contacts: 0
  guard_share: 0.008533
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.931978
  endstop_contacts: 0
  guard_share: 0.004778
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.915517
  endstop_contacts: 0
  guard_share: 0.002556
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.071912
  endstop_contacts: 0
  guard_share: 0.026067
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.024582
  endstop_contacts: 0
  guard_share: 0.017756
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.989563
  endstop_contacts: 0
  guard_share: 0.012422
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.97075
  endstop_contacts: 0
  guard_share: 0.008067
  admissible: true
