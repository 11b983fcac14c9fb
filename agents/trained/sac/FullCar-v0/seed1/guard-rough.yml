horizon_s: 0.05
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.65583
  endstop_contacts: 110
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.787297
  endstop_contacts: 34
  guard_share: 0.031722
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.746749
  endstop_contacts: 39
  guard_share: 0.018544
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.715718
  endstop_contacts: 56
  guard_share: 0.010372
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.691752
  endstop_contacts: 65
  guard_share: 0.005728
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.820513
  endstop_contacts: 23
  guard_share: 0.041989
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.777444
  endstop_contacts: 28
  guard_share: 0.026078
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.740912
  endstop_contacts: 32
  guard_share: 0.015717
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.708691
  endstop_contacts: 49
  guard_share: 0.009156
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.864774
  endstop_contacts: 23
  guard_share: 0.055078
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.821291
  endstop_contacts: 22
  guard_share: 0.037078
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.773852
  endstop_contacts: 29
  guard_share: 0.023511
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.735219
  endstop_contacts: 36
  guard_share: 0.014911
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.968563
  endstop_contacts: 14
  guard_share: 0.087494
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.915462
  endstop_contacts: 19
  guard_share: 0.063967
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.862272
  endstop_contacts: 18
  guard_share: 0.045489
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.814309
  endstop_contacts: 21
  guard_share: 0.032567
  admissible: true
