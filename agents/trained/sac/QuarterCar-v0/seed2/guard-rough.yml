horizon_s: 0.05
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.672506
  endstop_contacts: 60
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.991678
  endstop_contacts: 27
  guard_share: 0.043467
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.899163
  endstop_contacts: 27
  guard_share: 0.026489
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.762594
  endstop_contacts: 31
  guard_share: 0.0138
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.735541
  endstop_contacts: 41
  guard_share: 0.0086
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.078527
  endstop_contacts: 23
  guard_share: 0.055422
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.979118
  endstop_contacts: 25
  guard_share: 0.036933
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.809439
  endstop_contacts: 24
  guard_share: 0.020022
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.776173
  endstop_contacts: 31
  guard_share: 0.013222
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.189952
  endstop_contacts: 17
  guard_share: 0.071867
  admissible: false
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.082586
  endstop_contacts: 20
  guard_share: 0.050556
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.934736
  endstop_contacts: 20
  guard_share: 0.032289
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.831129
  endstop_contacts: 21
  guard_share: 0.020511
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.443153
  endstop_contacts: 13
  guard_share: 0.109444
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.314198
  endstop_contacts: 15
  guard_share: 0.081111
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.174846
  endstop_contacts: 14
  guard_share: 0.059733
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.013612
  endstop_contacts: 16
  guard_share: 0.043467
  admissible: true
