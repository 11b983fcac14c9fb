horizon_s: 0.01
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.600801
  endstop_contacts: 71
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.677392
  endstop_contacts: 11
  guard_share: 0.013606
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.638207
  endstop_contacts: 18
  guard_share: 0.007117
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.616793
  endstop_contacts: 18
  guard_share: 0.00355
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.609556
  endstop_contacts: 26
  guard_share: 0.001772
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.722724
  endstop_contacts: 10
  guard_share: 0.0212
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.664022
  endstop_contacts: 11
  guard_share: 0.011656
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.634564
  endstop_contacts: 14
  guard_share: 0.006372
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.620525
  endstop_contacts: 17
  guard_share: 0.003444
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.775384
  endstop_contacts: 7
  guard_share: 0.032133
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.717604
  endstop_contacts: 9
  guard_share: 0.019706
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.665726
  endstop_contacts: 11
  guard_share: 0.011539
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.641402
  endstop_contacts: 18
  guard_share: 0.006667
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.922984
  endstop_contacts: 3
  guard_share: 0.064356
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.85152
  endstop_contacts: 3
  guard_share: 0.044739
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.779975
  endstop_contacts: 6
  guard_share: 0.03105
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.724983
  endstop_contacts: 8
  guard_share: 0.020739
  admissible: true
