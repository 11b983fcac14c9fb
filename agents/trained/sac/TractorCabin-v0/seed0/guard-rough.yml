horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.879186
  endstop_contacts: 9
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.94253
  endstop_contacts: 0
  guard_share: 0.020667
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.904692
  endstop_contacts: 0
  guard_share: 0.011262
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.88942
  endstop_contacts: 0
  guard_share: 0.006071
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.884116
  endstop_contacts: 0
  guard_share: 0.002619
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.949804
  endstop_contacts: 0
  guard_share: 0.018
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.916487
  endstop_contacts: 0
  guard_share: 0.009143
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.895873
  endstop_contacts: 0
  guard_share: 0.005143
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.886944
  endstop_contacts: 0
  guard_share: 0.002429
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.981745
  endstop_contacts: 0
  guard_share: 0.017762
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.925368
  endstop_contacts: 0
  guard_share: 0.009619
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.905473
  endstop_contacts: 0
  guard_share: 0.005738
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.893305
  endstop_contacts: 0
  guard_share: 0.002738
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.064427
  endstop_contacts: 0
  guard_share: 0.028286
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.970696
  endstop_contacts: 0
  guard_share: 0.015214
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.940724
  endstop_contacts: 0
  guard_share: 0.008667
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.908007
  endstop_contacts: 0
  guard_share: 0.004476
  admissible: true
