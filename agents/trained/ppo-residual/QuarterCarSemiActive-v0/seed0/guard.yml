horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.852002
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.89352
  endstop_contacts: 0
  guard_share: 0.0058
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.877863
  endstop_contacts: 0
  guard_share: 0.003378
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.859824
  endstop_contacts: 0
  guard_share: 0.000911
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.856731
  endstop_contacts: 0
  guard_share: 0.0004
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.934286
  endstop_contacts: 0
  guard_share: 0.009378
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.902762
  endstop_contacts: 0
  guard_share: 0.0058
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.884481
  endstop_contacts: 0
  guard_share: 0.002511
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.869606
  endstop_contacts: 0
  guard_share: 0.001156
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.971297
  endstop_contacts: 0
  guard_share: 0.015133
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.933357
  endstop_contacts: 0
  guard_share: 0.008889
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.907998
  endstop_contacts: 0
  guard_share: 0.005133
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.887333
  endstop_contacts: 0
  guard_share: 0.002667
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.056915
  endstop_contacts: 0
  guard_share: 0.027667
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.008057
  endstop_contacts: 0
  guard_share: 0.019178
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.969577
  endstop_contacts: 0
  guard_share: 0.012867
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.940664
  endstop_contacts: 0
  guard_share: 0.008778
  admissible: true
