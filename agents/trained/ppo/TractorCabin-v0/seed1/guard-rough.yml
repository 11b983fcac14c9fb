horizon_s: 0.02
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 2.180203
  endstop_contacts: 108
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.20866
  endstop_contacts: 0
  guard_share: 0.03581
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 2.171914
  endstop_contacts: 0
  guard_share: 0.02531
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 2.143237
  endstop_contacts: 1
  guard_share: 0.01869
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 2.108554
  endstop_contacts: 11
  guard_share: 0.012714
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.239697
  endstop_contacts: 0
  guard_share: 0.035524
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.189683
  endstop_contacts: 0
  guard_share: 0.023619
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 2.156329
  endstop_contacts: 0
  guard_share: 0.016119
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 2.133239
  endstop_contacts: 0
  guard_share: 0.011357
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.254298
  endstop_contacts: 0
  guard_share: 0.034857
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.210013
  endstop_contacts: 0
  guard_share: 0.023548
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 2.169945
  endstop_contacts: 0
  guard_share: 0.015952
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 2.136411
  endstop_contacts: 0
  guard_share: 0.01069
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.268466
  endstop_contacts: 0
  guard_share: 0.041929
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.231525
  endstop_contacts: 0
  guard_share: 0.029738
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.182179
  endstop_contacts: 0
  guard_share: 0.02131
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.157063
  endstop_contacts: 0
  guard_share: 0.01519
  admissible: true
