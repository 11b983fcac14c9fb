horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.76756
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.917976
  endstop_contacts: 0
  guard_share: 0.009444
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.851606
  endstop_contacts: 0
  guard_share: 0.004022
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.772926
  endstop_contacts: 0
  guard_share: 0.0006
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.769767
  endstop_contacts: 0
  guard_share: 0.000244
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.940012
  endstop_contacts: 0
  guard_share: 0.0116
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.884171
  endstop_contacts: 0
  guard_share: 0.006311
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.781634
  endstop_contacts: 0
  guard_share: 0.001244
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.774672
  endstop_contacts: 0
  guard_share: 0.000533
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.975784
  endstop_contacts: 0
  guard_share: 0.017
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.921185
  endstop_contacts: 0
  guard_share: 0.008867
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.802424
  endstop_contacts: 0
  guard_share: 0.002689
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.783017
  endstop_contacts: 0
  guard_share: 0.001244
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.076869
  endstop_contacts: 0
  guard_share: 0.030422
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.016005
  endstop_contacts: 0
  guard_share: 0.019267
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.94418
  endstop_contacts: 0
  guard_share: 0.010956
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.830064
  endstop_contacts: 0
  guard_share: 0.004711
  admissible: true
