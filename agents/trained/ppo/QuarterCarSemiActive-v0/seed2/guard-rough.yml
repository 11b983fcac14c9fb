horizon_s: 0.03
margin: 0.7
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.985513
  endstop_contacts: 162
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.065078
  endstop_contacts: 23
  guard_share: 0.042778
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 2.009134
  endstop_contacts: 29
  guard_share: 0.030667
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.964333
  endstop_contacts: 40
  guard_share: 0.020956
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.931508
  endstop_contacts: 57
  guard_share: 0.014133
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.167949
  endstop_contacts: 17
  guard_share: 0.0542
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.08487
  endstop_contacts: 19
  guard_share: 0.038867
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 2.027716
  endstop_contacts: 24
  guard_share: 0.0266
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.983832
  endstop_contacts: 38
  guard_share: 0.018867
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.260711
  endstop_contacts: 14
  guard_share: 0.066556
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.182214
  endstop_contacts: 16
  guard_share: 0.049422
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 2.107041
  endstop_contacts: 18
  guard_share: 0.035667
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 2.05177
  endstop_contacts: 22
  guard_share: 0.026422
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.422214
  endstop_contacts: 6
  guard_share: 0.096578
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.338859
  endstop_contacts: 7
  guard_share: 0.075111
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.268321
  endstop_contacts: 12
  guard_share: 0.058822
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.206838
  endstop_contacts: 14
  guard_share: 0.045356
  admissible: true
