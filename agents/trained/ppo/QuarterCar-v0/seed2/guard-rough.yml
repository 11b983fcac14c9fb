horizon_s: 0.05
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.761185
  endstop_contacts: 43
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.026979
  endstop_contacts: 23
  guard_share: 0.036267
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.937097
  endstop_contacts: 26
  guard_share: 0.021444
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.827327
  endstop_contacts: 22
  guard_share: 0.011067
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.803546
  endstop_contacts: 29
  guard_share: 0.006733
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.103819
  endstop_contacts: 19
  guard_share: 0.0482
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.009353
  endstop_contacts: 19
  guard_share: 0.031022
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.874579
  endstop_contacts: 20
  guard_share: 0.017689
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.839374
  endstop_contacts: 20
  guard_share: 0.010956
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.195136
  endstop_contacts: 15
  guard_share: 0.0636
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.096558
  endstop_contacts: 15
  guard_share: 0.043667
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.946415
  endstop_contacts: 19
  guard_share: 0.027378
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.895057
  endstop_contacts: 20
  guard_share: 0.018467
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.403486
  endstop_contacts: 12
  guard_share: 0.0972
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.298619
  endstop_contacts: 13
  guard_share: 0.072956
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.197733
  endstop_contacts: 14
  guard_share: 0.054311
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.044376
  endstop_contacts: 13
  guard_share: 0.038911
  admissible: true
