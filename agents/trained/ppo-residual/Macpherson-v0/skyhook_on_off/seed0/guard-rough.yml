horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.605308
  endstop_contacts: 596
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.646754
  endstop_contacts: 548
  guard_share: 0.077281
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.638605
  endstop_contacts: 547
  guard_share: 0.059585
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.630881
  endstop_contacts: 555
  guard_share: 0.046067
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.623685
  endstop_contacts: 564
  guard_share: 0.035052
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.659887
  endstop_contacts: 548
  guard_share: 0.096689
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.652295
  endstop_contacts: 552
  guard_share: 0.076437
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.6458
  endstop_contacts: 546
  guard_share: 0.060837
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.638014
  endstop_contacts: 554
  guard_share: 0.04743
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.678319
  endstop_contacts: 564
  guard_share: 0.118193
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.666639
  endstop_contacts: 551
  guard_share: 0.095681
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.656918
  endstop_contacts: 548
  guard_share: 0.077778
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.650825
  endstop_contacts: 547
  guard_share: 0.062637
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.722597
  endstop_contacts: 580
  guard_share: 0.161941
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.711237
  endstop_contacts: 579
  guard_share: 0.137119
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.700707
  endstop_contacts: 565
  guard_share: 0.114926
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.691176
  endstop_contacts: 568
  guard_share: 0.097185
  admissible: true
