horizon_s: 0.05
margin: 0.7
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.620329
  endstop_contacts: 659
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.685853
  endstop_contacts: 636
  guard_share: 0.088467
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.677978
  endstop_contacts: 648
  guard_share: 0.073896
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.672763
  endstop_contacts: 658
  guard_share: 0.062252
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.670102
  endstop_contacts: 664
  guard_share: 0.054481
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.689082
  endstop_contacts: 633
  guard_share: 0.103059
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.689244
  endstop_contacts: 632
  guard_share: 0.087089
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.679615
  endstop_contacts: 650
  guard_share: 0.074022
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.671333
  endstop_contacts: 662
  guard_share: 0.063785
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.697574
  endstop_contacts: 643
  guard_share: 0.120852
  admissible: false
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.690884
  endstop_contacts: 644
  guard_share: 0.102319
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.687425
  endstop_contacts: 641
  guard_share: 0.087193
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.674118
  endstop_contacts: 658
  guard_share: 0.075393
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.766478
  endstop_contacts: 641
  guard_share: 0.157407
  admissible: false
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.73575
  endstop_contacts: 631
  guard_share: 0.135696
  admissible: false
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.718063
  endstop_contacts: 639
  guard_share: 0.118185
  admissible: false
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.711222
  endstop_contacts: 638
  guard_share: 0.102926
  admissible: false
