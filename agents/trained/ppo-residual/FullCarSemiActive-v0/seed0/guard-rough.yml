horizon_s: 0.01
margin: 0.6
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.859314
  endstop_contacts: 193
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.923571
  endstop_contacts: 18
  guard_share: 0.026089
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.893917
  endstop_contacts: 26
  guard_share: 0.016583
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.885017
  endstop_contacts: 38
  guard_share: 0.010828
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.86884
  endstop_contacts: 67
  guard_share: 0.00705
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.986237
  endstop_contacts: 8
  guard_share: 0.036694
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.952425
  endstop_contacts: 15
  guard_share: 0.024939
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.922058
  endstop_contacts: 24
  guard_share: 0.017361
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.904671
  endstop_contacts: 30
  guard_share: 0.012161
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.054691
  endstop_contacts: 7
  guard_share: 0.04975
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.005655
  endstop_contacts: 13
  guard_share: 0.03535
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.978597
  endstop_contacts: 12
  guard_share: 0.026189
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.948379
  endstop_contacts: 17
  guard_share: 0.0193
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.153371
  endstop_contacts: 4
  guard_share: 0.077544
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.106962
  endstop_contacts: 5
  guard_share: 0.059317
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.066787
  endstop_contacts: 5
  guard_share: 0.04635
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.037519
  endstop_contacts: 11
  guard_share: 0.036317
  admissible: true
