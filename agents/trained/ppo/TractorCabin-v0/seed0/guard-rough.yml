horizon_s: 0.01
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.897738
  endstop_contacts: 188
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.957973
  endstop_contacts: 0
  guard_share: 0.052857
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.817962
  endstop_contacts: 0
  guard_share: 0.036214
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.697371
  endstop_contacts: 0
  guard_share: 0.024548
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.60301
  endstop_contacts: 13
  guard_share: 0.015881
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.072365
  endstop_contacts: 0
  guard_share: 0.048619
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.946139
  endstop_contacts: 0
  guard_share: 0.031929
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.823587
  endstop_contacts: 0
  guard_share: 0.021143
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.719024
  endstop_contacts: 1
  guard_share: 0.013738
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.104789
  endstop_contacts: 0
  guard_share: 0.045952
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.998439
  endstop_contacts: 0
  guard_share: 0.030714
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.893363
  endstop_contacts: 0
  guard_share: 0.020238
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.790521
  endstop_contacts: 0
  guard_share: 0.014071
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.164734
  endstop_contacts: 0
  guard_share: 0.050571
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.082698
  endstop_contacts: 0
  guard_share: 0.036571
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.003296
  endstop_contacts: 0
  guard_share: 0.026405
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.925789
  endstop_contacts: 0
  guard_share: 0.018738
  admissible: true
