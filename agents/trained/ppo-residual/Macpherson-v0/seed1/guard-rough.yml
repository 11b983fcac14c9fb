horizon_s: 0.05
margin: 0.7
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.625049
  endstop_contacts: 651
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.693136
  endstop_contacts: 642
  guard_share: 0.086489
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.681736
  endstop_contacts: 650
  guard_share: 0.071837
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.67942
  endstop_contacts: 651
  guard_share: 0.061111
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.67655
  endstop_contacts: 653
  guard_share: 0.053444
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.706527
  endstop_contacts: 636
  guard_share: 0.102178
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.704402
  endstop_contacts: 642
  guard_share: 0.085467
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.684177
  endstop_contacts: 648
  guard_share: 0.072681
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.680239
  endstop_contacts: 652
  guard_share: 0.063052
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.714804
  endstop_contacts: 646
  guard_share: 0.119556
  admissible: false
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.704491
  endstop_contacts: 638
  guard_share: 0.101474
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.694628
  endstop_contacts: 648
  guard_share: 0.085363
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.686553
  endstop_contacts: 650
  guard_share: 0.074244
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.771278
  endstop_contacts: 644
  guard_share: 0.156037
  admissible: false
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.756408
  endstop_contacts: 635
  guard_share: 0.134667
  admissible: false
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.746141
  endstop_contacts: 644
  guard_share: 0.117407
  admissible: false
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.726582
  endstop_contacts: 639
  guard_share: 0.102474
  admissible: false
