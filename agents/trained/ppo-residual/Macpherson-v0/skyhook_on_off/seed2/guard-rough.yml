horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.607116
  endstop_contacts: 597
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.645513
  endstop_contacts: 542
  guard_share: 0.076326
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.637675
  endstop_contacts: 547
  guard_share: 0.058659
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.630971
  endstop_contacts: 556
  guard_share: 0.045896
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.624638
  endstop_contacts: 561
  guard_share: 0.03463
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.659487
  endstop_contacts: 544
  guard_share: 0.095919
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.650629
  endstop_contacts: 550
  guard_share: 0.075733
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.644865
  endstop_contacts: 540
  guard_share: 0.060296
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.638166
  endstop_contacts: 545
  guard_share: 0.047341
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.678151
  endstop_contacts: 561
  guard_share: 0.117919
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.665911
  endstop_contacts: 548
  guard_share: 0.095111
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.658155
  endstop_contacts: 548
  guard_share: 0.076911
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.651441
  endstop_contacts: 543
  guard_share: 0.062126
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.721941
  endstop_contacts: 576
  guard_share: 0.161341
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.710582
  endstop_contacts: 568
  guard_share: 0.136496
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.701622
  endstop_contacts: 567
  guard_share: 0.114444
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.690685
  endstop_contacts: 560
  guard_share: 0.096644
  admissible: true
