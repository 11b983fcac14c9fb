horizon_s: 0.03
margin: 0.7
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.914497
  endstop_contacts: 362
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.933163
  endstop_contacts: 44
  guard_share: 0.036378
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.919305
  endstop_contacts: 75
  guard_share: 0.024272
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.905065
  endstop_contacts: 114
  guard_share: 0.016811
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.900177
  endstop_contacts: 187
  guard_share: 0.011072
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.971349
  endstop_contacts: 26
  guard_share: 0.045894
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.951495
  endstop_contacts: 34
  guard_share: 0.032867
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.933896
  endstop_contacts: 52
  guard_share: 0.023156
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.917741
  endstop_contacts: 85
  guard_share: 0.016056
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.011478
  endstop_contacts: 16
  guard_share: 0.057944
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.98276
  endstop_contacts: 21
  guard_share: 0.042744
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.958793
  endstop_contacts: 30
  guard_share: 0.031017
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.945037
  endstop_contacts: 44
  guard_share: 0.022567
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.093424
  endstop_contacts: 7
  guard_share: 0.086167
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.054317
  endstop_contacts: 8
  guard_share: 0.065861
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.023077
  endstop_contacts: 15
  guard_share: 0.051717
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.000612
  endstop_contacts: 21
  guard_share: 0.040578
  admissible: true
