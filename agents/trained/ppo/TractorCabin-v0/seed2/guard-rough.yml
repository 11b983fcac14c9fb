horizon_s: 0.02
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.909298
  endstop_contacts: 97
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.953223
  endstop_contacts: 0
  guard_share: 0.029
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.911453
  endstop_contacts: 0
  guard_share: 0.019762
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.880651
  endstop_contacts: 0
  guard_share: 0.014762
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.86104
  endstop_contacts: 8
  guard_share: 0.010976
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.98552
  endstop_contacts: 0
  guard_share: 0.028738
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.938921
  endstop_contacts: 0
  guard_share: 0.017095
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.901308
  endstop_contacts: 0
  guard_share: 0.011024
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.8776
  endstop_contacts: 0
  guard_share: 0.007619
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.007799
  endstop_contacts: 0
  guard_share: 0.030786
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.951744
  endstop_contacts: 0
  guard_share: 0.017167
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.919212
  endstop_contacts: 0
  guard_share: 0.009976
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.893257
  endstop_contacts: 0
  guard_share: 0.00681
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.082101
  endstop_contacts: 0
  guard_share: 0.044071
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.005135
  endstop_contacts: 0
  guard_share: 0.027
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.957131
  endstop_contacts: 0
  guard_share: 0.016667
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.924312
  endstop_contacts: 0
  guard_share: 0.010381
  admissible: true
