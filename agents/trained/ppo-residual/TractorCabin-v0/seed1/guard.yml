horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.568979
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.627487
  endstop_contacts: 0
  guard_share: 0.005429
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.582863
  endstop_contacts: 0
  guard_share: 0.001286
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.573177
  endstop_contacts: 0
  guard_share: 0.000405
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.56932
  endstop_contacts: 0
  guard_share: 9.5e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.683221
  endstop_contacts: 0
  guard_share: 0.004714
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.612059
  endstop_contacts: 0
  guard_share: 0.001714
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.583191
  endstop_contacts: 0
  guard_share: 0.000429
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.572753
  endstop_contacts: 0
  guard_share: 0.000143
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.745873
  endstop_contacts: 0
  guard_share: 0.005143
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.661566
  endstop_contacts: 0
  guard_share: 0.002333
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.59944
  endstop_contacts: 0
  guard_share: 0.000714
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.579528
  endstop_contacts: 0
  guard_share: 0.000167
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.822625
  endstop_contacts: 0
  guard_share: 0.00719
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.774722
  endstop_contacts: 0
  guard_share: 0.004738
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.698145
  endstop_contacts: 0
  guard_share: 0.002667
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.640526
  endstop_contacts: 0
  guard_share: 0.001214
  admissible: true
