horizon_s: 0.02
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.755135
  endstop_contacts: 127
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.920093
  endstop_contacts: 0
  guard_share: 0.047452
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.785909
  endstop_contacts: 0
  guard_share: 0.031762
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.660731
  endstop_contacts: 1
  guard_share: 0.019738
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.584001
  endstop_contacts: 9
  guard_share: 0.011452
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.041677
  endstop_contacts: 0
  guard_share: 0.045476
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.91325
  endstop_contacts: 0
  guard_share: 0.029214
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.787701
  endstop_contacts: 0
  guard_share: 0.017476
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.683124
  endstop_contacts: 0
  guard_share: 0.010857
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.081769
  endstop_contacts: 0
  guard_share: 0.043357
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.974544
  endstop_contacts: 0
  guard_share: 0.027952
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.86261
  endstop_contacts: 0
  guard_share: 0.01819
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.76478
  endstop_contacts: 0
  guard_share: 0.011976
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.149259
  endstop_contacts: 0
  guard_share: 0.048286
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.062079
  endstop_contacts: 0
  guard_share: 0.033738
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.982971
  endstop_contacts: 0
  guard_share: 0.024476
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.898343
  endstop_contacts: 0
  guard_share: 0.017262
  admissible: true
