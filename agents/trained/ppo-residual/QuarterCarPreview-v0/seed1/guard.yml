horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.514307
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.554041
  endstop_contacts: 0
  guard_share: 0.001756
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.517658
  endstop_contacts: 0
  guard_share: 0.0002
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.514865
  endstop_contacts: 0
  guard_share: 4.4e-05
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.514307
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.583425
  endstop_contacts: 0
  guard_share: 0.003067
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.524098
  endstop_contacts: 0
  guard_share: 0.000578
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.517386
  endstop_contacts: 0
  guard_share: 0.000156
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.514307
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.626215
  endstop_contacts: 0
  guard_share: 0.005711
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.535687
  endstop_contacts: 0
  guard_share: 0.001222
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.524842
  endstop_contacts: 0
  guard_share: 0.000489
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.518415
  endstop_contacts: 0
  guard_share: 0.000156
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.742631
  endstop_contacts: 0
  guard_share: 0.0154
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.679421
  endstop_contacts: 0
  guard_share: 0.008289
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.575339
  endstop_contacts: 0
  guard_share: 0.003289
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.54573
  endstop_contacts: 0
  guard_share: 0.001467
  admissible: true
