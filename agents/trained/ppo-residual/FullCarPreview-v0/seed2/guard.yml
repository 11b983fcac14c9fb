horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.226189
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.242718
  endstop_contacts: 0
  guard_share: 0.001106
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.228127
  endstop_contacts: 0
  guard_share: 0.000244
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.226675
  endstop_contacts: 0
  guard_share: 5.6e-05
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.226354
  endstop_contacts: 0
  guard_share: 6.0e-06
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.252856
  endstop_contacts: 0
  guard_share: 0.001956
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.231272
  endstop_contacts: 0
  guard_share: 0.000467
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.228224
  endstop_contacts: 0
  guard_share: 0.000156
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.226625
  endstop_contacts: 0
  guard_share: 2.8e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.268077
  endstop_contacts: 0
  guard_share: 0.003567
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.236859
  endstop_contacts: 0
  guard_share: 0.000994
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.231343
  endstop_contacts: 0
  guard_share: 0.000383
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.228812
  endstop_contacts: 0
  guard_share: 0.00015
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.333679
  endstop_contacts: 0
  guard_share: 0.012578
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.28617
  endstop_contacts: 0
  guard_share: 0.006117
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.256077
  endstop_contacts: 0
  guard_share: 0.002761
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.242905
  endstop_contacts: 0
  guard_share: 0.001194
  admissible: true
