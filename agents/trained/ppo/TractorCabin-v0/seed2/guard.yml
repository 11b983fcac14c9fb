horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.754112
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.766556
  endstop_contacts: 0
  guard_share: 0.001667
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.757654
  endstop_contacts: 0
  guard_share: 0.000452
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.755269
  endstop_contacts: 0
  guard_share: 0.000119
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.754781
  endstop_contacts: 0
  guard_share: 4.8e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.785512
  endstop_contacts: 0
  guard_share: 0.001714
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.765366
  endstop_contacts: 0
  guard_share: 0.000524
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.756632
  endstop_contacts: 0
  guard_share: 0.000119
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.755173
  endstop_contacts: 0
  guard_share: 4.8e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.803984
  endstop_contacts: 0
  guard_share: 0.002452
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.777861
  endstop_contacts: 0
  guard_share: 0.000857
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.764441
  endstop_contacts: 0
  guard_share: 0.000405
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.755902
  endstop_contacts: 0
  guard_share: 7.1e-05
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.85531
  endstop_contacts: 0
  guard_share: 0.004714
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.815285
  endstop_contacts: 0
  guard_share: 0.002214
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.787156
  endstop_contacts: 0
  guard_share: 0.000976
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.7736
  endstop_contacts: 0
  guard_share: 0.0005
  admissible: true
