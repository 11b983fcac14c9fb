horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.908105
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.93902
  endstop_contacts: 0
  guard_share: 0.005952
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.927172
  endstop_contacts: 0
  guard_share: 0.002738
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.912994
  endstop_contacts: 0
  guard_share: 0.001286
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.909594
  endstop_contacts: 0
  guard_share: 0.000357
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.940879
  endstop_contacts: 0
  guard_share: 0.003952
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.925829
  endstop_contacts: 0
  guard_share: 0.001976
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.916285
  endstop_contacts: 0
  guard_share: 0.000929
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.913924
  endstop_contacts: 0
  guard_share: 0.000381
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.944618
  endstop_contacts: 0
  guard_share: 0.004167
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.93224
  endstop_contacts: 0
  guard_share: 0.001929
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.920426
  endstop_contacts: 0
  guard_share: 0.001
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.913429
  endstop_contacts: 0
  guard_share: 0.000452
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.947899
  endstop_contacts: 0
  guard_share: 0.007048
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.933375
  endstop_contacts: 0
  guard_share: 0.00369
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.935594
  endstop_contacts: 0
  guard_share: 0.002143
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.92183
  endstop_contacts: 0
  guard_share: 0.001071
  admissible: true
