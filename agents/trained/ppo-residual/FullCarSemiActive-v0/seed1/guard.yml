horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.447127
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.459714
  endstop_contacts: 0
  guard_share: 0.002806
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.452174
  endstop_contacts: 0
  guard_share: 0.00095
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.451163
  endstop_contacts: 0
  guard_share: 0.000222
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.447265
  endstop_contacts: 0
  guard_share: 0.000106
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.47513
  endstop_contacts: 0
  guard_share: 0.005778
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.459599
  endstop_contacts: 0
  guard_share: 0.002478
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.453387
  endstop_contacts: 0
  guard_share: 0.001072
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.451535
  endstop_contacts: 0
  guard_share: 0.000422
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.493698
  endstop_contacts: 0
  guard_share: 0.009633
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.475171
  endstop_contacts: 0
  guard_share: 0.005244
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.464968
  endstop_contacts: 0
  guard_share: 0.002667
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.459789
  endstop_contacts: 0
  guard_share: 0.001517
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.53436
  endstop_contacts: 0
  guard_share: 0.021044
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.510276
  endstop_contacts: 0
  guard_share: 0.013522
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.493367
  endstop_contacts: 0
  guard_share: 0.008706
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.480671
  endstop_contacts: 0
  guard_share: 0.005722
  admissible: true
