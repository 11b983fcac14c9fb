horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.734948
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.861713
  endstop_contacts: 0
  guard_share: 0.008222
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.794246
  endstop_contacts: 0
  guard_share: 0.0032
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.74086
  endstop_contacts: 0
  guard_share: 0.000556
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.736312
  endstop_contacts: 0
  guard_share: 0.000133
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.888555
  endstop_contacts: 0
  guard_share: 0.010867
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.822829
  endstop_contacts: 0
  guard_share: 0.004867
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.749199
  endstop_contacts: 0
  guard_share: 0.001222
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.740716
  endstop_contacts: 0
  guard_share: 0.000467
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.936456
  endstop_contacts: 0
  guard_share: 0.017244
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.869622
  endstop_contacts: 0
  guard_share: 0.0086
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.774939
  endstop_contacts: 0
  guard_share: 0.002667
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.748564
  endstop_contacts: 0
  guard_share: 0.001022
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.079669
  endstop_contacts: 0
  guard_share: 0.035089
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.991258
  endstop_contacts: 0
  guard_share: 0.021156
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.906375
  endstop_contacts: 0
  guard_share: 0.011578
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.803628
  endstop_contacts: 0
  guard_share: 0.005267
  admissible: true
