horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.416831
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.424325
  endstop_contacts: 0
  guard_share: 0.002217
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.419091
  endstop_contacts: 0
  guard_share: 0.000628
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.417229
  endstop_contacts: 0
  guard_share: 8.9e-05
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.416854
  endstop_contacts: 0
  guard_share: 1.7e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.429573
  endstop_contacts: 0
  guard_share: 0.003561
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.421893
  endstop_contacts: 0
  guard_share: 0.001233
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.418291
  endstop_contacts: 0
  guard_share: 0.000256
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.41703
  endstop_contacts: 0
  guard_share: 5.0e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.440131
  endstop_contacts: 0
  guard_share: 0.006333
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.42797
  endstop_contacts: 0
  guard_share: 0.002517
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.420977
  endstop_contacts: 0
  guard_share: 0.0008
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.418486
  endstop_contacts: 0
  guard_share: 0.000267
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.476666
  endstop_contacts: 0
  guard_share: 0.016083
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.451454
  endstop_contacts: 0
  guard_share: 0.008194
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.436175
  endstop_contacts: 0
  guard_share: 0.004083
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.427699
  endstop_contacts: 0
  guard_share: 0.001928
  admissible: true
