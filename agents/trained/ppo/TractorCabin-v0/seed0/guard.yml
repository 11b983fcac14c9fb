horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.668161
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.694279
  endstop_contacts: 0
  guard_share: 0.003143
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.678432
  endstop_contacts: 0
  guard_share: 0.000929
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.671446
  endstop_contacts: 0
  guard_share: 0.000286
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.668707
  endstop_contacts: 0
  guard_share: 2.4e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.728699
  endstop_contacts: 0
  guard_share: 0.00331
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.693481
  endstop_contacts: 0
  guard_share: 0.001071
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.677104
  endstop_contacts: 0
  guard_share: 0.000429
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.670537
  endstop_contacts: 0
  guard_share: 9.5e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.766429
  endstop_contacts: 0
  guard_share: 0.003952
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.718829
  endstop_contacts: 0
  guard_share: 0.00169
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.686735
  endstop_contacts: 0
  guard_share: 0.000476
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.675727
  endstop_contacts: 0
  guard_share: 0.000214
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.84698
  endstop_contacts: 0
  guard_share: 0.008071
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.779558
  endstop_contacts: 0
  guard_share: 0.00369
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.735571
  endstop_contacts: 0
  guard_share: 0.001976
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.708729
  endstop_contacts: 0
  guard_share: 0.000952
  admissible: true
