horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.692967
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.873131
  endstop_contacts: 0
  guard_share: 0.013911
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.814401
  endstop_contacts: 0
  guard_share: 0.007156
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.701008
  endstop_contacts: 0
  guard_share: 0.000889
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.695097
  endstop_contacts: 0
  guard_share: 0.000222
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.90485
  endstop_contacts: 0
  guard_share: 0.016289
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.841249
  endstop_contacts: 0
  guard_share: 0.009222
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.713049
  endstop_contacts: 0
  guard_share: 0.001667
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.701795
  endstop_contacts: 0
  guard_share: 0.000733
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.965423
  endstop_contacts: 0
  guard_share: 0.023
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.888141
  endstop_contacts: 0
  guard_share: 0.012978
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.777624
  endstop_contacts: 0
  guard_share: 0.004644
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.715824
  endstop_contacts: 0
  guard_share: 0.001578
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.127682
  endstop_contacts: 0
  guard_share: 0.041844
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.039401
  endstop_contacts: 0
  guard_share: 0.026356
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.917868
  endstop_contacts: 0
  guard_share: 0.014689
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.783379
  endstop_contacts: 0
  guard_share: 0.006533
  admissible: true
