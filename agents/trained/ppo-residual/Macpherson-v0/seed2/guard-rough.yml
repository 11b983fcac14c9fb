horizon_s: 0.05
margin: 0.6
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.618303
  endstop_contacts: 673
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.686265
  endstop_contacts: 641
  guard_share: 0.090378
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.680674
  endstop_contacts: 664
  guard_share: 0.075148
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.67597
  endstop_contacts: 663
  guard_share: 0.063852
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.673093
  endstop_contacts: 657
  guard_share: 0.055711
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.695013
  endstop_contacts: 644
  guard_share: 0.105296
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.691908
  endstop_contacts: 653
  guard_share: 0.088704
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.680163
  endstop_contacts: 658
  guard_share: 0.075452
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.674654
  endstop_contacts: 655
  guard_share: 0.065452
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.699684
  endstop_contacts: 640
  guard_share: 0.121993
  admissible: false
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.694293
  endstop_contacts: 638
  guard_share: 0.103674
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.685963
  endstop_contacts: 653
  guard_share: 0.088726
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.67928
  endstop_contacts: 651
  guard_share: 0.0768
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.765798
  endstop_contacts: 622
  guard_share: 0.157763
  admissible: false
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.741441
  endstop_contacts: 637
  guard_share: 0.136533
  admissible: false
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.719653
  endstop_contacts: 641
  guard_share: 0.118963
  admissible: false
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.715539
  endstop_contacts: 643
  guard_share: 0.104356
  admissible: false
