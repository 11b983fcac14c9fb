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
  mean_a_w: 1.784231
  endstop_contacts: 0
  guard_share: 0.036667
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.689839
  endstop_contacts: 0
  guard_share: 0.025357
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.606029
  endstop_contacts: 0
  guard_share: 0.019476
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.530079
  endstop_contacts: 8
  guard_share: 0.013095
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.889913
  endstop_contacts: 0
  guard_share: 0.027476
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.793354
  endstop_contacts: 0
  guard_share: 0.020024
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.700422
  endstop_contacts: 0
  guard_share: 0.014
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.636531
  endstop_contacts: 0
  guard_share: 0.010643
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.953676
  endstop_contacts: 0
  guard_share: 0.024762
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.867118
  endstop_contacts: 0
  guard_share: 0.017881
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.779601
  endstop_contacts: 0
  guard_share: 0.013524
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.711706
  endstop_contacts: 0
  guard_share: 0.010214
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.062891
  endstop_contacts: 0
  guard_share: 0.030643
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.980874
  endstop_contacts: 0
  guard_share: 0.021952
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.913144
  endstop_contacts: 0
  guard_share: 0.016595
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.831311
  endstop_contacts: 0
  guard_share: 0.012214
  admissible: true
