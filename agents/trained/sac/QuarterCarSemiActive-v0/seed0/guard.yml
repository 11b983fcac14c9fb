horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.962882
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.007221
  endstop_contacts: 0
  guard_share: 0.009578
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.990046
  endstop_contacts: 0
  guard_share: 0.005044
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.977387
  endstop_contacts: 0
  guard_share: 0.003044
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.970025
  endstop_contacts: 0
  guard_share: 0.002022
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.026948
  endstop_contacts: 0
  guard_share: 0.012244
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.007846
  endstop_contacts: 0
  guard_share: 0.007289
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.994374
  endstop_contacts: 0
  guard_share: 0.004133
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.979498
  endstop_contacts: 0
  guard_share: 0.002733
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.051373
  endstop_contacts: 0
  guard_share: 0.016111
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.029603
  endstop_contacts: 0
  guard_share: 0.010111
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.006745
  endstop_contacts: 0
  guard_share: 0.005889
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.991989
  endstop_contacts: 0
  guard_share: 0.003667
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.09828
  endstop_contacts: 0
  guard_share: 0.026956
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.077299
  endstop_contacts: 0
  guard_share: 0.017867
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.050962
  endstop_contacts: 0
  guard_share: 0.011489
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.027735
  endstop_contacts: 0
  guard_share: 0.007889
  admissible: true
