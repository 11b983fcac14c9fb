horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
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
  mean_a_w: 0.628863
  endstop_contacts: 0
  guard_share: 0.005429
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.582866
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
  mean_a_w: 0.682893
  endstop_contacts: 0
  guard_share: 0.004643
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.614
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
  mean_a_w: 0.747116
  endstop_contacts: 0
  guard_share: 0.005167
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
  mean_a_w: 0.825453
  endstop_contacts: 0
  guard_share: 0.007214
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.775089
  endstop_contacts: 0
  guard_share: 0.004714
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
