horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.449114
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.462256
  endstop_contacts: 0
  guard_share: 0.003033
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.453729
  endstop_contacts: 0
  guard_share: 0.000883
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.451817
  endstop_contacts: 0
  guard_share: 0.000239
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.449253
  endstop_contacts: 0
  guard_share: 0.000122
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.477153
  endstop_contacts: 0
  guard_share: 0.005806
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.460453
  endstop_contacts: 0
  guard_share: 0.002372
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.454904
  endstop_contacts: 0
  guard_share: 0.000994
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.452376
  endstop_contacts: 0
  guard_share: 0.000422
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.494723
  endstop_contacts: 0
  guard_share: 0.009672
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.4753
  endstop_contacts: 0
  guard_share: 0.005122
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.464923
  endstop_contacts: 0
  guard_share: 0.002622
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.460465
  endstop_contacts: 0
  guard_share: 0.0014
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.530906
  endstop_contacts: 0
  guard_share: 0.020656
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.507809
  endstop_contacts: 0
  guard_share: 0.013511
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.491302
  endstop_contacts: 0
  guard_share: 0.008572
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.482627
  endstop_contacts: 0
  guard_share: 0.005489
  admissible: true
