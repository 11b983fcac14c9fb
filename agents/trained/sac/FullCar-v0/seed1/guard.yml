horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.280362
  endstop_contacts: 10
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.382246
  endstop_contacts: 0
  guard_share: 0.014139
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.352249
  endstop_contacts: 0
  guard_share: 0.007289
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.332987
  endstop_contacts: 0
  guard_share: 0.003689
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.305741
  endstop_contacts: 0
  guard_share: 0.001428
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.38919
  endstop_contacts: 0
  guard_share: 0.01555
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.361081
  endstop_contacts: 0
  guard_share: 0.008872
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.333719
  endstop_contacts: 0
  guard_share: 0.004278
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.307298
  endstop_contacts: 0
  guard_share: 0.001617
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.397728
  endstop_contacts: 0
  guard_share: 0.01825
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.377689
  endstop_contacts: 0
  guard_share: 0.011739
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.342041
  endstop_contacts: 0
  guard_share: 0.005594
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.31247
  endstop_contacts: 0
  guard_share: 0.002267
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.440322
  endstop_contacts: 0
  guard_share: 0.030617
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.40853
  endstop_contacts: 0
  guard_share: 0.018961
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.382796
  endstop_contacts: 0
  guard_share: 0.011806
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.342837
  endstop_contacts: 0
  guard_share: 0.005683
  admissible: true
