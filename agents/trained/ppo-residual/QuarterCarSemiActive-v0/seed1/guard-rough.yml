horizon_s: 0.02
margin: 0.6
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.709301
  endstop_contacts: 90
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.905418
  endstop_contacts: 23
  guard_share: 0.036378
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.851025
  endstop_contacts: 26
  guard_share: 0.026444
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.807183
  endstop_contacts: 32
  guard_share: 0.017822
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.77083
  endstop_contacts: 47
  guard_share: 0.011756
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.031979
  endstop_contacts: 14
  guard_share: 0.0506
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.942031
  endstop_contacts: 18
  guard_share: 0.036733
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.894677
  endstop_contacts: 26
  guard_share: 0.0256
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.849895
  endstop_contacts: 27
  guard_share: 0.018844
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.137048
  endstop_contacts: 7
  guard_share: 0.062867
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.067871
  endstop_contacts: 9
  guard_share: 0.047644
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.97538
  endstop_contacts: 17
  guard_share: 0.035533
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.933984
  endstop_contacts: 20
  guard_share: 0.026956
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.333939
  endstop_contacts: 2
  guard_share: 0.091489
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.24647
  endstop_contacts: 4
  guard_share: 0.0718
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.170925
  endstop_contacts: 4
  guard_share: 0.058067
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.097595
  endstop_contacts: 6
  guard_share: 0.044844
  admissible: true
