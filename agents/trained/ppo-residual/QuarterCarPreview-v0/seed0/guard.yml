horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.507462
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.538248
  endstop_contacts: 0
  guard_share: 0.0016
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.510737
  endstop_contacts: 0
  guard_share: 0.0002
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.508142
  endstop_contacts: 0
  guard_share: 4.4e-05
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.507462
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.574046
  endstop_contacts: 0
  guard_share: 0.003822
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.515928
  endstop_contacts: 0
  guard_share: 0.000511
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.51126
  endstop_contacts: 0
  guard_share: 0.000178
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.508018
  endstop_contacts: 0
  guard_share: 2.2e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.614358
  endstop_contacts: 0
  guard_share: 0.006022
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.52969
  endstop_contacts: 0
  guard_share: 0.001222
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.517407
  endstop_contacts: 0
  guard_share: 0.000489
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.512101
  endstop_contacts: 0
  guard_share: 0.0002
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.761886
  endstop_contacts: 0
  guard_share: 0.019178
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.668624
  endstop_contacts: 0
  guard_share: 0.009533
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.570254
  endstop_contacts: 0
  guard_share: 0.003756
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.542586
  endstop_contacts: 0
  guard_share: 0.001689
  admissible: true
