horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.962543
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.00383
  endstop_contacts: 0
  guard_share: 0.009289
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.991673
  endstop_contacts: 0
  guard_share: 0.005156
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.976587
  endstop_contacts: 0
  guard_share: 0.003133
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.969568
  endstop_contacts: 0
  guard_share: 0.002
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.029525
  endstop_contacts: 0
  guard_share: 0.012733
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.00651
  endstop_contacts: 0
  guard_share: 0.007044
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.994305
  endstop_contacts: 0
  guard_share: 0.004178
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.979659
  endstop_contacts: 0
  guard_share: 0.0028
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.050563
  endstop_contacts: 0
  guard_share: 0.016
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.030914
  endstop_contacts: 0
  guard_share: 0.010222
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.006404
  endstop_contacts: 0
  guard_share: 0.0058
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.992672
  endstop_contacts: 0
  guard_share: 0.003644
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.103408
  endstop_contacts: 0
  guard_share: 0.027178
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.075575
  endstop_contacts: 0
  guard_share: 0.017867
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.049007
  endstop_contacts: 0
  guard_share: 0.011378
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.025117
  endstop_contacts: 0
  guard_share: 0.007933
  admissible: true
