horizon_s: 0.03
margin: 0.7
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.91332
  endstop_contacts: 108
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.97828
  endstop_contacts: 37
  guard_share: 0.023828
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.958172
  endstop_contacts: 40
  guard_share: 0.014017
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.936774
  endstop_contacts: 48
  guard_share: 0.007928
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.924877
  endstop_contacts: 58
  guard_share: 0.004283
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.007537
  endstop_contacts: 26
  guard_share: 0.033289
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.980975
  endstop_contacts: 33
  guard_share: 0.020544
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.957508
  endstop_contacts: 40
  guard_share: 0.012561
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.938384
  endstop_contacts: 46
  guard_share: 0.00745
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.043848
  endstop_contacts: 17
  guard_share: 0.045361
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.010938
  endstop_contacts: 22
  guard_share: 0.029411
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.983782
  endstop_contacts: 31
  guard_share: 0.019028
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.960475
  endstop_contacts: 40
  guard_share: 0.012156
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.13244
  endstop_contacts: 8
  guard_share: 0.0741
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.085233
  endstop_contacts: 12
  guard_share: 0.052606
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.049054
  endstop_contacts: 17
  guard_share: 0.037483
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.018018
  endstop_contacts: 24
  guard_share: 0.02695
  admissible: false
