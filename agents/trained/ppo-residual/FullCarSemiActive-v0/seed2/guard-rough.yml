horizon_s: 0.02
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.863357
  endstop_contacts: 202
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.934265
  endstop_contacts: 17
  guard_share: 0.026517
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.906209
  endstop_contacts: 27
  guard_share: 0.016928
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.887528
  endstop_contacts: 40
  guard_share: 0.011083
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.876488
  endstop_contacts: 74
  guard_share: 0.007217
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.993426
  endstop_contacts: 9
  guard_share: 0.03725
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.954877
  endstop_contacts: 16
  guard_share: 0.02545
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.929109
  endstop_contacts: 23
  guard_share: 0.017633
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.909107
  endstop_contacts: 35
  guard_share: 0.012567
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.055817
  endstop_contacts: 6
  guard_share: 0.050278
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.012253
  endstop_contacts: 9
  guard_share: 0.03595
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.981824
  endstop_contacts: 9
  guard_share: 0.026222
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.954137
  endstop_contacts: 20
  guard_share: 0.01925
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.15841
  endstop_contacts: 2
  guard_share: 0.078333
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.112675
  endstop_contacts: 4
  guard_share: 0.0599
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.074361
  endstop_contacts: 4
  guard_share: 0.046783
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.040786
  endstop_contacts: 9
  guard_share: 0.036267
  admissible: true
