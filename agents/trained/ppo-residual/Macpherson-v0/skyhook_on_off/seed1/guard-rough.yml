horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.620653
  endstop_contacts: 598
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.652771
  endstop_contacts: 547
  guard_share: 0.078904
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.645955
  endstop_contacts: 559
  guard_share: 0.061015
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.638012
  endstop_contacts: 556
  guard_share: 0.048067
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.631371
  endstop_contacts: 563
  guard_share: 0.036956
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.66731
  endstop_contacts: 553
  guard_share: 0.097889
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.657951
  endstop_contacts: 555
  guard_share: 0.078622
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.649714
  endstop_contacts: 560
  guard_share: 0.063067
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.641671
  endstop_contacts: 548
  guard_share: 0.049763
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.683706
  endstop_contacts: 564
  guard_share: 0.11903
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.672256
  endstop_contacts: 555
  guard_share: 0.097474
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.66246
  endstop_contacts: 547
  guard_share: 0.079489
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.65465
  endstop_contacts: 553
  guard_share: 0.064437
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.724835
  endstop_contacts: 574
  guard_share: 0.163178
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.713831
  endstop_contacts: 577
  guard_share: 0.137948
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.702455
  endstop_contacts: 564
  guard_share: 0.116889
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.692891
  endstop_contacts: 573
  guard_share: 0.098896
  admissible: true
