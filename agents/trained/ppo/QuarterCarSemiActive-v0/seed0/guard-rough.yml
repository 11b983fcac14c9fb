horizon_s: 0.05
margin: 0.7
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 2.039194
  endstop_contacts: 185
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.033982
  endstop_contacts: 49
  guard_share: 0.051222
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.996131
  endstop_contacts: 56
  guard_share: 0.0378
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.972345
  endstop_contacts: 71
  guard_share: 0.026111
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.960655
  endstop_contacts: 104
  guard_share: 0.020022
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.122448
  endstop_contacts: 33
  guard_share: 0.062422
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.063488
  endstop_contacts: 35
  guard_share: 0.046244
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 2.01565
  endstop_contacts: 47
  guard_share: 0.033178
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.984966
  endstop_contacts: 68
  guard_share: 0.024511
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.208699
  endstop_contacts: 20
  guard_share: 0.075178
  admissible: false
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.128162
  endstop_contacts: 24
  guard_share: 0.056289
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 2.079921
  endstop_contacts: 35
  guard_share: 0.0422
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 2.04175
  endstop_contacts: 43
  guard_share: 0.032556
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.373954
  endstop_contacts: 11
  guard_share: 0.104444
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.300738
  endstop_contacts: 15
  guard_share: 0.082667
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.231051
  endstop_contacts: 18
  guard_share: 0.064511
  admissible: false
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.172016
  endstop_contacts: 21
  guard_share: 0.050667
  admissible: false
