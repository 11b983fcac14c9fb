horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.891316
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.9509
  endstop_contacts: 0
  guard_share: 0.004044
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.901334
  endstop_contacts: 0
  guard_share: 0.000689
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.892906
  endstop_contacts: 0
  guard_share: 0.000178
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.891733
  endstop_contacts: 0
  guard_share: 4.4e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.96978
  endstop_contacts: 0
  guard_share: 0.006333
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.910903
  endstop_contacts: 0
  guard_share: 0.001489
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.895445
  endstop_contacts: 0
  guard_share: 0.000444
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.892803
  endstop_contacts: 0
  guard_share: 0.000111
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.994796
  endstop_contacts: 0
  guard_share: 0.009644
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.929047
  endstop_contacts: 0
  guard_share: 0.003289
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.900128
  endstop_contacts: 0
  guard_share: 0.000933
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.896025
  endstop_contacts: 0
  guard_share: 0.000444
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.068855
  endstop_contacts: 0
  guard_share: 0.022356
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.01091
  endstop_contacts: 0
  guard_share: 0.011889
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.953152
  endstop_contacts: 0
  guard_share: 0.005578
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.917367
  endstop_contacts: 0
  guard_share: 0.0026
  admissible: true
