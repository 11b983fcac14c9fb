horizon_s: 0.05
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 2.032914
  endstop_contacts: 180
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.052093
  endstop_contacts: 40
  guard_share: 0.047889
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 2.013757
  endstop_contacts: 57
  guard_share: 0.034222
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.99126
  endstop_contacts: 67
  guard_share: 0.025556
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.974971
  endstop_contacts: 89
  guard_share: 0.019711
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.121524
  endstop_contacts: 33
  guard_share: 0.056778
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.079415
  endstop_contacts: 34
  guard_share: 0.043022
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 2.036398
  endstop_contacts: 44
  guard_share: 0.031444
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.997612
  endstop_contacts: 53
  guard_share: 0.023422
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.219357
  endstop_contacts: 20
  guard_share: 0.069067
  admissible: false
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.145149
  endstop_contacts: 22
  guard_share: 0.051133
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 2.085239
  endstop_contacts: 30
  guard_share: 0.039311
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 2.048062
  endstop_contacts: 35
  guard_share: 0.030378
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.379362
  endstop_contacts: 10
  guard_share: 0.096356
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.309181
  endstop_contacts: 14
  guard_share: 0.075444
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.240455
  endstop_contacts: 15
  guard_share: 0.0586
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.177513
  endstop_contacts: 21
  guard_share: 0.046956
  admissible: false
