horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.442338
  endstop_contacts: 0
  guard_share: 0.000972
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.447811
  endstop_contacts: 0
  guard_share: 0.002811
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.442422
  endstop_contacts: 0
  guard_share: 0.00075
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.442338
  endstop_contacts: 0
  guard_share: 0.000128
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.442338
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.461507
  endstop_contacts: 0
  guard_share: 0.005717
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.448491
  endstop_contacts: 0
  guard_share: 0.0026
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.442338
  endstop_contacts: 0
  guard_share: 0.000972
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.442338
  endstop_contacts: 0
  guard_share: 0.000333
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.480504
  endstop_contacts: 0
  guard_share: 0.009861
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.461828
  endstop_contacts: 0
  guard_share: 0.005294
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.451936
  endstop_contacts: 0
  guard_share: 0.002739
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.447239
  endstop_contacts: 0
  guard_share: 0.001483
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.520572
  endstop_contacts: 0
  guard_share: 0.021372
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.498227
  endstop_contacts: 0
  guard_share: 0.013839
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.481725
  endstop_contacts: 0
  guard_share: 0.009072
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.469406
  endstop_contacts: 0
  guard_share: 0.005861
  admissible: true
