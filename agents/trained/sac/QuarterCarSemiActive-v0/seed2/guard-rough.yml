horizon_s: 0.05
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.986322
  endstop_contacts: 150
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.056076
  endstop_contacts: 32
  guard_share: 0.043467
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 2.018658
  endstop_contacts: 41
  guard_share: 0.030178
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.98938
  endstop_contacts: 53
  guard_share: 0.022533
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.958061
  endstop_contacts: 70
  guard_share: 0.016133
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.138082
  endstop_contacts: 27
  guard_share: 0.053978
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.08028
  endstop_contacts: 27
  guard_share: 0.038467
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 2.027005
  endstop_contacts: 37
  guard_share: 0.027978
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.998267
  endstop_contacts: 41
  guard_share: 0.021044
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.223469
  endstop_contacts: 18
  guard_share: 0.065356
  admissible: false
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.15491
  endstop_contacts: 18
  guard_share: 0.047267
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 2.100244
  endstop_contacts: 28
  guard_share: 0.036756
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 2.054601
  endstop_contacts: 32
  guard_share: 0.027489
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.391067
  endstop_contacts: 8
  guard_share: 0.094044
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.315807
  endstop_contacts: 13
  guard_share: 0.072067
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.251246
  endstop_contacts: 15
  guard_share: 0.056311
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.183658
  endstop_contacts: 18
  guard_share: 0.044
  admissible: false
