horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.447079
  endstop_contacts: 0
  guard_share: 0.001039
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.45411
  endstop_contacts: 0
  guard_share: 0.002978
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.447771
  endstop_contacts: 0
  guard_share: 0.0007
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.447079
  endstop_contacts: 0
  guard_share: 0.000106
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.447079
  endstop_contacts: 0
  guard_share: 6.0e-06
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.467683
  endstop_contacts: 0
  guard_share: 0.005989
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.453565
  endstop_contacts: 0
  guard_share: 0.002522
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.447079
  endstop_contacts: 0
  guard_share: 0.001039
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.447079
  endstop_contacts: 0
  guard_share: 0.000339
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.487909
  endstop_contacts: 0
  guard_share: 0.010006
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.468708
  endstop_contacts: 0
  guard_share: 0.005333
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.457476
  endstop_contacts: 0
  guard_share: 0.002678
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.452273
  endstop_contacts: 0
  guard_share: 0.00145
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.526357
  endstop_contacts: 0
  guard_share: 0.021022
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.505965
  endstop_contacts: 0
  guard_share: 0.013594
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.485551
  endstop_contacts: 0
  guard_share: 0.008856
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.473417
  endstop_contacts: 0
  guard_share: 0.0057
  admissible: true
