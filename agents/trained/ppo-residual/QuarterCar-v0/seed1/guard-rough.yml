horizon_s: 0.03
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 2.055794
  endstop_contacts: 24
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.135919
  endstop_contacts: 17
  guard_share: 0.022444
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 2.114854
  endstop_contacts: 17
  guard_share: 0.014356
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 2.093347
  endstop_contacts: 17
  guard_share: 0.008844
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 2.067987
  endstop_contacts: 19
  guard_share: 0.004178
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.189742
  endstop_contacts: 15
  guard_share: 0.033978
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.153517
  endstop_contacts: 17
  guard_share: 0.021578
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 2.124363
  endstop_contacts: 17
  guard_share: 0.014022
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 2.091776
  endstop_contacts: 17
  guard_share: 0.008333
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.261065
  endstop_contacts: 14
  guard_share: 0.048689
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.208134
  endstop_contacts: 14
  guard_share: 0.032622
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 2.16777
  endstop_contacts: 15
  guard_share: 0.021778
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 2.128571
  endstop_contacts: 17
  guard_share: 0.014267
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.426523
  endstop_contacts: 11
  guard_share: 0.0828
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.35136
  endstop_contacts: 13
  guard_share: 0.059711
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.286501
  endstop_contacts: 13
  guard_share: 0.043111
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.232265
  endstop_contacts: 14
  guard_share: 0.032267
  admissible: true
