horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.941603
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.977758
  endstop_contacts: 0
  guard_share: 0.012489
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.960185
  endstop_contacts: 0
  guard_share: 0.008022
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.947224
  endstop_contacts: 0
  guard_share: 0.004578
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.942893
  endstop_contacts: 0
  guard_share: 0.001533
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.020962
  endstop_contacts: 0
  guard_share: 0.016289
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.981687
  endstop_contacts: 0
  guard_share: 0.0108
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.964879
  endstop_contacts: 0
  guard_share: 0.007067
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.953303
  endstop_contacts: 0
  guard_share: 0.002933
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.046747
  endstop_contacts: 0
  guard_share: 0.021578
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.025292
  endstop_contacts: 0
  guard_share: 0.014422
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.997187
  endstop_contacts: 0
  guard_share: 0.010089
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.971131
  endstop_contacts: 0
  guard_share: 0.005356
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.129946
  endstop_contacts: 0
  guard_share: 0.033156
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.095134
  endstop_contacts: 0
  guard_share: 0.023578
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.05768
  endstop_contacts: 0
  guard_share: 0.016911
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.030005
  endstop_contacts: 0
  guard_share: 0.012067
  admissible: true
