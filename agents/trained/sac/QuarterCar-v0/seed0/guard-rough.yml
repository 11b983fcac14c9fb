horizon_s: 0.05
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.662705
  endstop_contacts: 59
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.008024
  endstop_contacts: 27
  guard_share: 0.044311
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.924435
  endstop_contacts: 24
  guard_share: 0.028422
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.765582
  endstop_contacts: 28
  guard_share: 0.012956
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.713487
  endstop_contacts: 39
  guard_share: 0.0074
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.094873
  endstop_contacts: 21
  guard_share: 0.057422
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.004931
  endstop_contacts: 22
  guard_share: 0.039067
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.866171
  endstop_contacts: 21
  guard_share: 0.022178
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.762501
  endstop_contacts: 26
  guard_share: 0.012444
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.215245
  endstop_contacts: 18
  guard_share: 0.075444
  admissible: false
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.09115
  endstop_contacts: 19
  guard_share: 0.051422
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.965908
  endstop_contacts: 21
  guard_share: 0.033111
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.82899
  endstop_contacts: 23
  guard_share: 0.020733
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.462459
  endstop_contacts: 14
  guard_share: 0.113
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.33771
  endstop_contacts: 16
  guard_share: 0.084844
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.209721
  endstop_contacts: 17
  guard_share: 0.0624
  admissible: false
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.088591
  endstop_contacts: 15
  guard_share: 0.045667
  admissible: true
