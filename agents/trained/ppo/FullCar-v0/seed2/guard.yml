horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.443744
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.457488
  endstop_contacts: 0
  guard_share: 0.000683
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.452562
  endstop_contacts: 0
  guard_share: 0.000239
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.443776
  endstop_contacts: 0
  guard_share: 1.1e-05
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.443744
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.460003
  endstop_contacts: 0
  guard_share: 0.001344
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.453789
  endstop_contacts: 0
  guard_share: 0.000411
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.444134
  endstop_contacts: 0
  guard_share: 5.0e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.443812
  endstop_contacts: 0
  guard_share: 1.1e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.464894
  endstop_contacts: 0
  guard_share: 0.002933
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.457712
  endstop_contacts: 0
  guard_share: 0.001056
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.447755
  endstop_contacts: 0
  guard_share: 0.000272
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.444178
  endstop_contacts: 0
  guard_share: 5.0e-05
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.487774
  endstop_contacts: 0
  guard_share: 0.010044
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.473374
  endstop_contacts: 0
  guard_share: 0.004678
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.459369
  endstop_contacts: 0
  guard_share: 0.002039
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.449456
  endstop_contacts: 0
  guard_share: 0.000806
  admissible: true
