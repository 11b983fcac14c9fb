horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.509605
  endstop_contacts: 1
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.51986
  endstop_contacts: 0
  guard_share: 0.003783
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.515421
  endstop_contacts: 0
  guard_share: 0.002117
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.511061
  endstop_contacts: 0
  guard_share: 0.0012
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.509754
  endstop_contacts: 0
  guard_share: 0.000661
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.526289
  endstop_contacts: 0
  guard_share: 0.005489
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.519182
  endstop_contacts: 0
  guard_share: 0.002772
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.513776
  endstop_contacts: 0
  guard_share: 0.001461
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.510498
  endstop_contacts: 0
  guard_share: 0.000789
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.535807
  endstop_contacts: 0
  guard_share: 0.00825
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.525478
  endstop_contacts: 0
  guard_share: 0.004311
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.518034
  endstop_contacts: 0
  guard_share: 0.002111
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.512477
  endstop_contacts: 0
  guard_share: 0.001122
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.559337
  endstop_contacts: 0
  guard_share: 0.017861
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.546778
  endstop_contacts: 0
  guard_share: 0.010494
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.535467
  endstop_contacts: 0
  guard_share: 0.006183
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.524357
  endstop_contacts: 0
  guard_share: 0.003556
  admissible: true
