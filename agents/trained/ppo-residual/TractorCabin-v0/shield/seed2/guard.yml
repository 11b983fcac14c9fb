horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.458972
  endstop_contacts: 0
  guard_share: 0.00169
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.616839
  endstop_contacts: 0
  guard_share: 0.013881
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.527752
  endstop_contacts: 0
  guard_share: 0.006429
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.458972
  endstop_contacts: 0
  guard_share: 0.00169
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.458972
  endstop_contacts: 0
  guard_share: 2.4e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.738886
  endstop_contacts: 0
  guard_share: 0.01331
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.620837
  endstop_contacts: 0
  guard_share: 0.0065
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.528252
  endstop_contacts: 0
  guard_share: 0.002905
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.468507
  endstop_contacts: 0
  guard_share: 0.000548
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.792
  endstop_contacts: 0
  guard_share: 0.012548
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.681157
  endstop_contacts: 0
  guard_share: 0.007381
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.58274
  endstop_contacts: 0
  guard_share: 0.003667
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.517035
  endstop_contacts: 0
  guard_share: 0.00169
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.874097
  endstop_contacts: 0
  guard_share: 0.016905
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.79308
  endstop_contacts: 0
  guard_share: 0.010952
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.706982
  endstop_contacts: 0
  guard_share: 0.007119
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.63342
  endstop_contacts: 0
  guard_share: 0.004381
  admissible: true
