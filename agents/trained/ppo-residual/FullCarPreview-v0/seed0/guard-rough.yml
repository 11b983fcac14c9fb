horizon_s: 0.01
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.596506
  endstop_contacts: 67
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.670616
  endstop_contacts: 13
  guard_share: 0.013811
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.632881
  endstop_contacts: 16
  guard_share: 0.00705
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.61267
  endstop_contacts: 16
  guard_share: 0.003672
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.606053
  endstop_contacts: 30
  guard_share: 0.001839
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.71995
  endstop_contacts: 10
  guard_share: 0.021683
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.660473
  endstop_contacts: 12
  guard_share: 0.011656
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.629645
  endstop_contacts: 12
  guard_share: 0.006283
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.616752
  endstop_contacts: 15
  guard_share: 0.003467
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.772227
  endstop_contacts: 7
  guard_share: 0.032572
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.709241
  endstop_contacts: 9
  guard_share: 0.019772
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.662626
  endstop_contacts: 12
  guard_share: 0.011644
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.640412
  endstop_contacts: 16
  guard_share: 0.006794
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.924878
  endstop_contacts: 3
  guard_share: 0.064261
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.841297
  endstop_contacts: 4
  guard_share: 0.044922
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.774193
  endstop_contacts: 6
  guard_share: 0.030989
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.721814
  endstop_contacts: 8
  guard_share: 0.020861
  admissible: true
