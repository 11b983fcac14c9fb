horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.722672
  endstop_contacts: 87
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.728715
  endstop_contacts: 85
  guard_share: 0.014148
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.72682
  endstop_contacts: 85
  guard_share: 0.008659
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.724703
  endstop_contacts: 86
  guard_share: 0.005333
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.724173
  endstop_contacts: 89
  guard_share: 0.003607
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.732334
  endstop_contacts: 84
  guard_share: 0.020259
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.72926
  endstop_contacts: 88
  guard_share: 0.012452
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.726622
  endstop_contacts: 86
  guard_share: 0.00817
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.725309
  endstop_contacts: 85
  guard_share: 0.005452
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.739886
  endstop_contacts: 92
  guard_share: 0.029007
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.734514
  endstop_contacts: 91
  guard_share: 0.018607
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.73009
  endstop_contacts: 85
  guard_share: 0.012074
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.728197
  endstop_contacts: 87
  guard_share: 0.008393
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.756921
  endstop_contacts: 88
  guard_share: 0.052081
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.74857
  endstop_contacts: 91
  guard_share: 0.036496
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.741739
  endstop_contacts: 89
  guard_share: 0.025089
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.736371
  endstop_contacts: 90
  guard_share: 0.017933
  admissible: true
