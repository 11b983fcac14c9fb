horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.291483
  endstop_contacts: 32
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.459693
  endstop_contacts: 14
  guard_share: 0.017533
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.385416
  endstop_contacts: 15
  guard_share: 0.009711
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.34707
  endstop_contacts: 17
  guard_share: 0.005689
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.320009
  endstop_contacts: 14
  guard_share: 0.003244
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.553325
  endstop_contacts: 10
  guard_share: 0.026489
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.435922
  endstop_contacts: 10
  guard_share: 0.014956
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.387725
  endstop_contacts: 11
  guard_share: 0.008844
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.35419
  endstop_contacts: 12
  guard_share: 0.005467
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.665705
  endstop_contacts: 7
  guard_share: 0.039067
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.517445
  endstop_contacts: 10
  guard_share: 0.0234
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.454855
  endstop_contacts: 10
  guard_share: 0.015
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.401786
  endstop_contacts: 8
  guard_share: 0.009511
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.928696
  endstop_contacts: 3
  guard_share: 0.070222
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.803937
  endstop_contacts: 2
  guard_share: 0.049911
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.643237
  endstop_contacts: 6
  guard_share: 0.034444
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.570229
  endstop_contacts: 8
  guard_share: 0.024711
  admissible: true
