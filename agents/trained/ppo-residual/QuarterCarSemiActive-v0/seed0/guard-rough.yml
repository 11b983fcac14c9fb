horizon_s: 0.02
margin: 0.7
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.721064
  endstop_contacts: 93
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.908
  endstop_contacts: 18
  guard_share: 0.036489
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.869167
  endstop_contacts: 23
  guard_share: 0.026222
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.807716
  endstop_contacts: 24
  guard_share: 0.016911
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.779774
  endstop_contacts: 48
  guard_share: 0.011933
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.028151
  endstop_contacts: 9
  guard_share: 0.048978
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.961606
  endstop_contacts: 11
  guard_share: 0.035511
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.891313
  endstop_contacts: 18
  guard_share: 0.024356
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.83767
  endstop_contacts: 23
  guard_share: 0.017889
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.15434
  endstop_contacts: 4
  guard_share: 0.062822
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.085799
  endstop_contacts: 5
  guard_share: 0.046756
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.992692
  endstop_contacts: 13
  guard_share: 0.034067
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.936065
  endstop_contacts: 17
  guard_share: 0.026111
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.359414
  endstop_contacts: 1
  guard_share: 0.090067
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.257789
  endstop_contacts: 3
  guard_share: 0.071
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.178486
  endstop_contacts: 3
  guard_share: 0.055667
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.113827
  endstop_contacts: 6
  guard_share: 0.0444
  admissible: true
