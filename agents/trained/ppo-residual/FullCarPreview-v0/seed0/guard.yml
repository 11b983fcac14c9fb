horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.23159
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.261945
  endstop_contacts: 0
  guard_share: 0.001711
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.238796
  endstop_contacts: 0
  guard_share: 0.000356
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.232098
  endstop_contacts: 0
  guard_share: 5.0e-05
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.231755
  endstop_contacts: 0
  guard_share: 6.0e-06
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.274878
  endstop_contacts: 0
  guard_share: 0.002467
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.244793
  endstop_contacts: 0
  guard_share: 0.000683
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.23282
  endstop_contacts: 0
  guard_share: 0.000128
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.232011
  endstop_contacts: 0
  guard_share: 2.8e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.289353
  endstop_contacts: 0
  guard_share: 0.003978
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.254078
  endstop_contacts: 0
  guard_share: 0.001483
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.236457
  endstop_contacts: 0
  guard_share: 0.000356
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.233613
  endstop_contacts: 0
  guard_share: 0.000117
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.358196
  endstop_contacts: 0
  guard_share: 0.013117
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.305472
  endstop_contacts: 0
  guard_share: 0.006394
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.269953
  endstop_contacts: 0
  guard_share: 0.002967
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.246742
  endstop_contacts: 0
  guard_share: 0.0011
  admissible: true
