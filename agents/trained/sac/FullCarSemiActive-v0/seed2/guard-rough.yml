horizon_s: 0.03
margin: 0.7
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.921898
  endstop_contacts: 341
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.952408
  endstop_contacts: 41
  guard_share: 0.034628
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.931847
  endstop_contacts: 65
  guard_share: 0.023511
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.91835
  endstop_contacts: 109
  guard_share: 0.01625
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.913713
  endstop_contacts: 163
  guard_share: 0.010489
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.98832
  endstop_contacts: 24
  guard_share: 0.04415
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.958589
  endstop_contacts: 36
  guard_share: 0.031033
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.938494
  endstop_contacts: 50
  guard_share: 0.021778
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.920768
  endstop_contacts: 65
  guard_share: 0.014767
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.022345
  endstop_contacts: 13
  guard_share: 0.055278
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.993114
  endstop_contacts: 14
  guard_share: 0.040567
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.972358
  endstop_contacts: 37
  guard_share: 0.029539
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.949341
  endstop_contacts: 39
  guard_share: 0.021072
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.101835
  endstop_contacts: 7
  guard_share: 0.084028
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.064033
  endstop_contacts: 10
  guard_share: 0.064117
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.033493
  endstop_contacts: 11
  guard_share: 0.049056
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.0125
  endstop_contacts: 16
  guard_share: 0.038328
  admissible: true
