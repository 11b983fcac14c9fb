horizon_s: 0.03
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.644723
  endstop_contacts: 4
  guard_share: 0.026738
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.01485
  endstop_contacts: 0
  guard_share: 0.068167
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.841
  endstop_contacts: 0
  guard_share: 0.045833
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.644723
  endstop_contacts: 4
  guard_share: 0.026738
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.644723
  endstop_contacts: 4
  guard_share: 0.007286
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.132329
  endstop_contacts: 0
  guard_share: 0.062238
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.020192
  endstop_contacts: 0
  guard_share: 0.047381
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.860501
  endstop_contacts: 0
  guard_share: 0.030476
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.675501
  endstop_contacts: 1
  guard_share: 0.014524
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.129759
  endstop_contacts: 0
  guard_share: 0.055143
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.027443
  endstop_contacts: 0
  guard_share: 0.041381
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.921645
  endstop_contacts: 0
  guard_share: 0.03081
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.83248
  endstop_contacts: 0
  guard_share: 0.021238
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.13829
  endstop_contacts: 0
  guard_share: 0.057857
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.058822
  endstop_contacts: 0
  guard_share: 0.043881
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.976428
  endstop_contacts: 0
  guard_share: 0.034429
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.905069
  endstop_contacts: 0
  guard_share: 0.026714
  admissible: true
