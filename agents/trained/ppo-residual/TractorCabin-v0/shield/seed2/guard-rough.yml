horizon_s: 0.02
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.559721
  endstop_contacts: 2
  guard_share: 0.029143
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.01121
  endstop_contacts: 0
  guard_share: 0.071095
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.796596
  endstop_contacts: 0
  guard_share: 0.049524
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.559721
  endstop_contacts: 2
  guard_share: 0.029143
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.559721
  endstop_contacts: 2
  guard_share: 0.00719
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.176116
  endstop_contacts: 0
  guard_share: 0.0665
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.065715
  endstop_contacts: 0
  guard_share: 0.049833
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.895304
  endstop_contacts: 1
  guard_share: 0.034024
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.66988
  endstop_contacts: 0
  guard_share: 0.01681
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.155703
  endstop_contacts: 0
  guard_share: 0.058095
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.069228
  endstop_contacts: 0
  guard_share: 0.042738
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.96885
  endstop_contacts: 0
  guard_share: 0.033714
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.858562
  endstop_contacts: 0
  guard_share: 0.023333
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.178129
  endstop_contacts: 0
  guard_share: 0.060167
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.103581
  endstop_contacts: 0
  guard_share: 0.046286
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.009711
  endstop_contacts: 0
  guard_share: 0.036476
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.943776
  endstop_contacts: 0
  guard_share: 0.029405
  admissible: true
