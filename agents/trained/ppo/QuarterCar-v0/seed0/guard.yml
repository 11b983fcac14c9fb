horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.755939
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.863992
  endstop_contacts: 0
  guard_share: 0.007244
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.781659
  endstop_contacts: 0
  guard_share: 0.0018
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.759245
  endstop_contacts: 0
  guard_share: 0.000356
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.756424
  endstop_contacts: 0
  guard_share: 4.4e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.895285
  endstop_contacts: 0
  guard_share: 0.010667
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.801068
  endstop_contacts: 0
  guard_share: 0.0032
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.76769
  endstop_contacts: 0
  guard_share: 0.000956
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.759598
  endstop_contacts: 0
  guard_share: 0.000333
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.949793
  endstop_contacts: 0
  guard_share: 0.016067
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.861806
  endstop_contacts: 0
  guard_share: 0.0068
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.787489
  endstop_contacts: 0
  guard_share: 0.002311
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.770857
  endstop_contacts: 0
  guard_share: 0.001022
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.082919
  endstop_contacts: 0
  guard_share: 0.033222
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.005929
  endstop_contacts: 0
  guard_share: 0.020444
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.893622
  endstop_contacts: 0
  guard_share: 0.010511
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.827098
  endstop_contacts: 0
  guard_share: 0.005378
  admissible: true
