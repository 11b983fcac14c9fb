horizon_s: 0.02
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.298938
  endstop_contacts: 36
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.483562
  endstop_contacts: 13
  guard_share: 0.020267
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.398822
  endstop_contacts: 17
  guard_share: 0.011333
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.36323
  endstop_contacts: 20
  guard_share: 0.006667
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.335182
  endstop_contacts: 23
  guard_share: 0.003867
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.580715
  endstop_contacts: 12
  guard_share: 0.0304
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.45139
  endstop_contacts: 12
  guard_share: 0.016778
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.39889
  endstop_contacts: 14
  guard_share: 0.009889
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.363753
  endstop_contacts: 18
  guard_share: 0.006178
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.69414
  endstop_contacts: 11
  guard_share: 0.043511
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.531515
  endstop_contacts: 11
  guard_share: 0.025689
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.465948
  endstop_contacts: 12
  guard_share: 0.016556
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.40954
  endstop_contacts: 14
  guard_share: 0.010244
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.953158
  endstop_contacts: 4
  guard_share: 0.076311
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.811446
  endstop_contacts: 4
  guard_share: 0.053289
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.655955
  endstop_contacts: 4
  guard_share: 0.036711
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.577098
  endstop_contacts: 9
  guard_share: 0.026067
  admissible: true
