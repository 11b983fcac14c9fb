horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.874474
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.917979
  endstop_contacts: 0
  guard_share: 0.002667
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.898011
  endstop_contacts: 0
  guard_share: 0.001467
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.879038
  endstop_contacts: 0
  guard_share: 0.000333
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.874639
  endstop_contacts: 0
  guard_share: 2.2e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.923177
  endstop_contacts: 0
  guard_share: 0.004067
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.903557
  endstop_contacts: 0
  guard_share: 0.001933
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.886305
  endstop_contacts: 0
  guard_share: 0.000778
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.8758
  endstop_contacts: 0
  guard_share: 8.9e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.948805
  endstop_contacts: 0
  guard_share: 0.007933
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.916395
  endstop_contacts: 0
  guard_share: 0.003267
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.897986
  endstop_contacts: 0
  guard_share: 0.001556
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.878119
  endstop_contacts: 0
  guard_share: 0.000333
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.030975
  endstop_contacts: 0
  guard_share: 0.020289
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.971723
  endstop_contacts: 0
  guard_share: 0.010244
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.93781
  endstop_contacts: 0
  guard_share: 0.005467
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.90975
  endstop_contacts: 0
  guard_share: 0.002711
  admissible: true
