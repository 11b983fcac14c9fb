horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.234528
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.266159
  endstop_contacts: 0
  guard_share: 0.001389
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.24339
  endstop_contacts: 0
  guard_share: 0.000394
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.235006
  endstop_contacts: 0
  guard_share: 5.6e-05
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.234669
  endstop_contacts: 0
  guard_share: 1.7e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.278731
  endstop_contacts: 0
  guard_share: 0.00225
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.247337
  endstop_contacts: 0
  guard_share: 0.000606
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.235606
  endstop_contacts: 0
  guard_share: 0.0001
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.234928
  endstop_contacts: 0
  guard_share: 2.8e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.291654
  endstop_contacts: 0
  guard_share: 0.003817
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.26321
  endstop_contacts: 0
  guard_share: 0.001406
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.238776
  endstop_contacts: 0
  guard_share: 0.000306
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.236205
  endstop_contacts: 0
  guard_share: 0.0001
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.352564
  endstop_contacts: 0
  guard_share: 0.012811
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.314972
  endstop_contacts: 0
  guard_share: 0.0064
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.272838
  endstop_contacts: 0
  guard_share: 0.002828
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.249945
  endstop_contacts: 0
  guard_share: 0.001139
  admissible: true
