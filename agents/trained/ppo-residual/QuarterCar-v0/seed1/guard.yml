horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.970822
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.994177
  endstop_contacts: 0
  guard_share: 0.003289
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.990537
  endstop_contacts: 0
  guard_share: 0.002178
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.985154
  endstop_contacts: 0
  guard_share: 0.001422
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.970822
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.007731
  endstop_contacts: 0
  guard_share: 0.005267
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.996364
  endstop_contacts: 0
  guard_share: 0.002956
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.990946
  endstop_contacts: 0
  guard_share: 0.001956
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.973938
  endstop_contacts: 0
  guard_share: 0.000467
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.029747
  endstop_contacts: 0
  guard_share: 0.008956
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.010415
  endstop_contacts: 0
  guard_share: 0.004711
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.9968
  endstop_contacts: 0
  guard_share: 0.0028
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.98163
  endstop_contacts: 0
  guard_share: 0.001267
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.100114
  endstop_contacts: 0
  guard_share: 0.020711
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.06278
  endstop_contacts: 0
  guard_share: 0.012133
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.034351
  endstop_contacts: 0
  guard_share: 0.007178
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.008728
  endstop_contacts: 0
  guard_share: 0.004044
  admissible: true
