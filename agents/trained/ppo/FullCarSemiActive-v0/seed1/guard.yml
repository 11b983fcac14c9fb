horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.508748
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.519236
  endstop_contacts: 0
  guard_share: 0.003683
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.514171
  endstop_contacts: 0
  guard_share: 0.002039
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.510291
  endstop_contacts: 0
  guard_share: 0.001178
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.508974
  endstop_contacts: 0
  guard_share: 0.000617
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.525717
  endstop_contacts: 0
  guard_share: 0.005472
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.518141
  endstop_contacts: 0
  guard_share: 0.002778
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.512292
  endstop_contacts: 0
  guard_share: 0.001483
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.509807
  endstop_contacts: 0
  guard_share: 0.000811
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.535276
  endstop_contacts: 0
  guard_share: 0.008467
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.525245
  endstop_contacts: 0
  guard_share: 0.004144
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.517145
  endstop_contacts: 0
  guard_share: 0.002217
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.511764
  endstop_contacts: 0
  guard_share: 0.001128
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.557545
  endstop_contacts: 0
  guard_share: 0.017428
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.54634
  endstop_contacts: 0
  guard_share: 0.010572
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.534903
  endstop_contacts: 0
  guard_share: 0.006278
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.523607
  endstop_contacts: 0
  guard_share: 0.003544
  admissible: true
