horizon_s: 0.01
margin: 0.7
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.940552
  endstop_contacts: 8
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.982846
  endstop_contacts: 0
  guard_share: 0.012089
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.968368
  endstop_contacts: 0
  guard_share: 0.007711
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.955701
  endstop_contacts: 5
  guard_share: 0.004044
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.948674
  endstop_contacts: 5
  guard_share: 0.002556
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.00619
  endstop_contacts: 0
  guard_share: 0.015089
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.988717
  endstop_contacts: 0
  guard_share: 0.009978
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.971504
  endstop_contacts: 0
  guard_share: 0.005244
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.958259
  endstop_contacts: 5
  guard_share: 0.003644
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.034414
  endstop_contacts: 0
  guard_share: 0.019511
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.003451
  endstop_contacts: 0
  guard_share: 0.013022
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.993102
  endstop_contacts: 0
  guard_share: 0.007933
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.971482
  endstop_contacts: 0
  guard_share: 0.004911
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.093434
  endstop_contacts: 0
  guard_share: 0.033044
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.054963
  endstop_contacts: 0
  guard_share: 0.022356
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.033622
  endstop_contacts: 0
  guard_share: 0.015156
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.009546
  endstop_contacts: 0
  guard_share: 0.010178
  admissible: true
