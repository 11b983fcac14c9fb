horizon_s: 0.01
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.792684
  endstop_contacts: 169
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.786258
  endstop_contacts: 0
  guard_share: 0.036548
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.701965
  endstop_contacts: 0
  guard_share: 0.0265
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.618228
  endstop_contacts: 0
  guard_share: 0.019619
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.539891
  endstop_contacts: 6
  guard_share: 0.0145
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.890364
  endstop_contacts: 0
  guard_share: 0.028286
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.788469
  endstop_contacts: 0
  guard_share: 0.019643
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.706102
  endstop_contacts: 0
  guard_share: 0.014143
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.637704
  endstop_contacts: 0
  guard_share: 0.01081
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.958235
  endstop_contacts: 0
  guard_share: 0.023976
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.861608
  endstop_contacts: 0
  guard_share: 0.018143
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.78029
  endstop_contacts: 0
  guard_share: 0.013476
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.708986
  endstop_contacts: 0
  guard_share: 0.010262
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.065419
  endstop_contacts: 0
  guard_share: 0.030238
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.987637
  endstop_contacts: 0
  guard_share: 0.022048
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.913112
  endstop_contacts: 0
  guard_share: 0.016214
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.823756
  endstop_contacts: 0
  guard_share: 0.012238
  admissible: true
