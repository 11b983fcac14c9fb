horizon_s: 0.05
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.932481
  endstop_contacts: 432
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.954867
  endstop_contacts: 65
  guard_share: 0.039867
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.93112
  endstop_contacts: 103
  guard_share: 0.029078
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.920449
  endstop_contacts: 138
  guard_share: 0.020589
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.91409
  endstop_contacts: 209
  guard_share: 0.014889
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.991587
  endstop_contacts: 25
  guard_share: 0.048939
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.967512
  endstop_contacts: 47
  guard_share: 0.036056
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.94767
  endstop_contacts: 66
  guard_share: 0.026583
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.931853
  endstop_contacts: 108
  guard_share: 0.019583
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.029495
  endstop_contacts: 12
  guard_share: 0.06085
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.004475
  endstop_contacts: 26
  guard_share: 0.046006
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.980907
  endstop_contacts: 35
  guard_share: 0.034117
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.960888
  endstop_contacts: 60
  guard_share: 0.025622
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.108471
  endstop_contacts: 5
  guard_share: 0.089739
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.072642
  endstop_contacts: 10
  guard_share: 0.069594
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.048648
  endstop_contacts: 16
  guard_share: 0.055228
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.021961
  endstop_contacts: 20
  guard_share: 0.04355
  admissible: true
