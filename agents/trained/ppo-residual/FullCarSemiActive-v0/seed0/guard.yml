horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.444204
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.457184
  endstop_contacts: 0
  guard_share: 0.002728
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.447439
  endstop_contacts: 0
  guard_share: 0.000817
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.447167
  endstop_contacts: 0
  guard_share: 0.000183
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.445025
  endstop_contacts: 0
  guard_share: 7.8e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.470371
  endstop_contacts: 0
  guard_share: 0.005417
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.45719
  endstop_contacts: 0
  guard_share: 0.002267
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.451747
  endstop_contacts: 0
  guard_share: 0.000928
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.44716
  endstop_contacts: 0
  guard_share: 0.000356
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.490997
  endstop_contacts: 0
  guard_share: 0.00945
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.468529
  endstop_contacts: 0
  guard_share: 0.004939
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.460653
  endstop_contacts: 0
  guard_share: 0.002472
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.455957
  endstop_contacts: 0
  guard_share: 0.001417
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.529342
  endstop_contacts: 0
  guard_share: 0.020561
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.504568
  endstop_contacts: 0
  guard_share: 0.0131
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.488993
  endstop_contacts: 0
  guard_share: 0.008417
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.477113
  endstop_contacts: 0
  guard_share: 0.005456
  admissible: true
