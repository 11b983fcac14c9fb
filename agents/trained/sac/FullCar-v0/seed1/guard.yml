horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.278551
  endstop_contacts: 14
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.380875
  endstop_contacts: 0
  guard_share: 0.013378
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.355556
  endstop_contacts: 0
  guard_share: 0.007322
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.332646
  endstop_contacts: 0
  guard_share: 0.003783
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.306401
  endstop_contacts: 0
  guard_share: 0.001561
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.388182
  endstop_contacts: 0
  guard_share: 0.015439
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.364635
  endstop_contacts: 0
  guard_share: 0.008806
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.339427
  endstop_contacts: 0
  guard_share: 0.004689
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.309345
  endstop_contacts: 0
  guard_share: 0.001844
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.398767
  endstop_contacts: 0
  guard_share: 0.018311
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.379838
  endstop_contacts: 0
  guard_share: 0.011656
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.345894
  endstop_contacts: 0
  guard_share: 0.005711
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.314965
  endstop_contacts: 0
  guard_share: 0.002389
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.44095
  endstop_contacts: 0
  guard_share: 0.030172
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.406965
  endstop_contacts: 0
  guard_share: 0.018922
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.381389
  endstop_contacts: 0
  guard_share: 0.011428
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.343535
  endstop_contacts: 0
  guard_share: 0.005806
  admissible: true
