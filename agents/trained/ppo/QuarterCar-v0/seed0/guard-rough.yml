horizon_s: 0.03
margin: 0.7
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.73679
  endstop_contacts: 32
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.956742
  endstop_contacts: 18
  guard_share: 0.031333
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.847281
  endstop_contacts: 21
  guard_share: 0.017244
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.799752
  endstop_contacts: 23
  guard_share: 0.009933
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.774194
  endstop_contacts: 24
  guard_share: 0.005667
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.042333
  endstop_contacts: 18
  guard_share: 0.0454
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.91728
  endstop_contacts: 17
  guard_share: 0.026978
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.848027
  endstop_contacts: 20
  guard_share: 0.016311
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.809821
  endstop_contacts: 21
  guard_share: 0.0102
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.162121
  endstop_contacts: 16
  guard_share: 0.062667
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.033918
  endstop_contacts: 15
  guard_share: 0.0406
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.921807
  endstop_contacts: 17
  guard_share: 0.026178
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.872431
  endstop_contacts: 18
  guard_share: 0.017667
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.407813
  endstop_contacts: 12
  guard_share: 0.100422
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.277509
  endstop_contacts: 14
  guard_share: 0.073178
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.133897
  endstop_contacts: 16
  guard_share: 0.052867
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.038529
  endstop_contacts: 14
  guard_share: 0.039511
  admissible: true
