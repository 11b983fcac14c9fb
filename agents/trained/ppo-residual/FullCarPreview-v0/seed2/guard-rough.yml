horizon_s: 0.01
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.589154
  endstop_contacts: 69
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.650402
  endstop_contacts: 14
  guard_share: 0.013028
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.619058
  endstop_contacts: 14
  guard_share: 0.006939
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.605679
  endstop_contacts: 15
  guard_share: 0.003617
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.599219
  endstop_contacts: 26
  guard_share: 0.001861
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.693566
  endstop_contacts: 10
  guard_share: 0.021
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.645512
  endstop_contacts: 12
  guard_share: 0.011567
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.623417
  endstop_contacts: 13
  guard_share: 0.006339
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.608669
  endstop_contacts: 15
  guard_share: 0.003383
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.749102
  endstop_contacts: 7
  guard_share: 0.032061
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.689898
  endstop_contacts: 11
  guard_share: 0.019367
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.65659
  endstop_contacts: 12
  guard_share: 0.011778
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.632886
  endstop_contacts: 14
  guard_share: 0.006856
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.900926
  endstop_contacts: 5
  guard_share: 0.064044
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.823339
  endstop_contacts: 6
  guard_share: 0.044622
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.756664
  endstop_contacts: 6
  guard_share: 0.030811
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.715308
  endstop_contacts: 7
  guard_share: 0.021056
  admissible: true
