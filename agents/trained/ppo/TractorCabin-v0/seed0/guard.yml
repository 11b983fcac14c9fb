horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.667613
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.69514
  endstop_contacts: 0
  guard_share: 0.003167
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.678204
  endstop_contacts: 0
  guard_share: 0.000929
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.670879
  endstop_contacts: 0
  guard_share: 0.000286
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.668149
  endstop_contacts: 0
  guard_share: 4.8e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.728927
  endstop_contacts: 0
  guard_share: 0.003429
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.693336
  endstop_contacts: 0
  guard_share: 0.001095
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.676472
  endstop_contacts: 0
  guard_share: 0.000405
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.669975
  endstop_contacts: 0
  guard_share: 9.5e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.764906
  endstop_contacts: 0
  guard_share: 0.004024
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.718568
  endstop_contacts: 0
  guard_share: 0.001738
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.686636
  endstop_contacts: 0
  guard_share: 0.000524
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.675853
  endstop_contacts: 0
  guard_share: 0.000262
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.847291
  endstop_contacts: 0
  guard_share: 0.008143
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.779041
  endstop_contacts: 0
  guard_share: 0.003786
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.73486
  endstop_contacts: 0
  guard_share: 0.001976
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.707642
  endstop_contacts: 0
  guard_share: 0.000952
  admissible: true
