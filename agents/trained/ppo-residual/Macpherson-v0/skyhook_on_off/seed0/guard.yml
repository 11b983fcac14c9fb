horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.729703
  endstop_contacts: 85
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.734168
  endstop_contacts: 79
  guard_share: 0.013659
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.732495
  endstop_contacts: 81
  guard_share: 0.008533
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.731647
  endstop_contacts: 82
  guard_share: 0.005089
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.730775
  endstop_contacts: 84
  guard_share: 0.003437
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.737735
  endstop_contacts: 83
  guard_share: 0.020037
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.735125
  endstop_contacts: 79
  guard_share: 0.012363
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.733291
  endstop_contacts: 78
  guard_share: 0.007844
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.732294
  endstop_contacts: 83
  guard_share: 0.005378
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.744145
  endstop_contacts: 87
  guard_share: 0.028437
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.73934
  endstop_contacts: 83
  guard_share: 0.018185
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.736365
  endstop_contacts: 79
  guard_share: 0.012074
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.734456
  endstop_contacts: 79
  guard_share: 0.008111
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.760422
  endstop_contacts: 89
  guard_share: 0.051015
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.75255
  endstop_contacts: 89
  guard_share: 0.035941
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.746624
  endstop_contacts: 90
  guard_share: 0.024852
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.741727
  endstop_contacts: 84
  guard_share: 0.017881
  admissible: true
