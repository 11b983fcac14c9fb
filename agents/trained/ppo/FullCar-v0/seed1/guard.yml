horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.452741
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.458229
  endstop_contacts: 0
  guard_share: 0.000717
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.453235
  endstop_contacts: 0
  guard_share: 7.2e-05
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.452789
  endstop_contacts: 0
  guard_share: 6.0e-06
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.452741
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.462011
  endstop_contacts: 0
  guard_share: 0.001467
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.454154
  endstop_contacts: 0
  guard_share: 0.000267
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.453224
  endstop_contacts: 0
  guard_share: 5.6e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.452741
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.469077
  endstop_contacts: 0
  guard_share: 0.003056
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.45751
  endstop_contacts: 0
  guard_share: 0.000906
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.454114
  endstop_contacts: 0
  guard_share: 0.000211
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.453204
  endstop_contacts: 0
  guard_share: 5.0e-05
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.493977
  endstop_contacts: 0
  guard_share: 0.010072
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.476257
  endstop_contacts: 0
  guard_share: 0.004472
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.463831
  endstop_contacts: 0
  guard_share: 0.001978
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.458118
  endstop_contacts: 0
  guard_share: 0.000839
  admissible: true
