horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.604073
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.677231
  endstop_contacts: 0
  guard_share: 0.004405
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.628776
  endstop_contacts: 0
  guard_share: 0.001333
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.607702
  endstop_contacts: 0
  guard_share: 0.00019
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.605294
  endstop_contacts: 0
  guard_share: 7.1e-05
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.716888
  endstop_contacts: 0
  guard_share: 0.003571
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.665283
  endstop_contacts: 0
  guard_share: 0.001595
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.61878
  endstop_contacts: 0
  guard_share: 0.000333
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.608404
  endstop_contacts: 0
  guard_share: 4.8e-05
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.761768
  endstop_contacts: 0
  guard_share: 0.00369
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.702962
  endstop_contacts: 0
  guard_share: 0.001881
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.641203
  endstop_contacts: 0
  guard_share: 0.000619
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.616117
  endstop_contacts: 0
  guard_share: 0.000167
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.865951
  endstop_contacts: 0
  guard_share: 0.00531
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.792117
  endstop_contacts: 0
  guard_share: 0.003286
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.726812
  endstop_contacts: 0
  guard_share: 0.001762
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.6763
  endstop_contacts: 0
  guard_share: 0.000857
  admissible: true
