horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.505554
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.559191
  endstop_contacts: 0
  guard_share: 0.002778
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.512153
  endstop_contacts: 0
  guard_share: 0.000533
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.507149
  endstop_contacts: 0
  guard_share: 0.000133
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.505554
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.602583
  endstop_contacts: 0
  guard_share: 0.005489
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.520397
  endstop_contacts: 0
  guard_share: 0.000956
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.511275
  endstop_contacts: 0
  guard_share: 0.000356
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.507144
  endstop_contacts: 0
  guard_share: 8.9e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.642639
  endstop_contacts: 0
  guard_share: 0.0082
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.538508
  endstop_contacts: 0
  guard_share: 0.002156
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.520824
  endstop_contacts: 0
  guard_share: 0.000822
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.512638
  endstop_contacts: 0
  guard_share: 0.000311
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.770811
  endstop_contacts: 0
  guard_share: 0.020289
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.678387
  endstop_contacts: 0
  guard_share: 0.010267
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.583996
  endstop_contacts: 0
  guard_share: 0.004778
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.548103
  endstop_contacts: 0
  guard_share: 0.002111
  admissible: true
