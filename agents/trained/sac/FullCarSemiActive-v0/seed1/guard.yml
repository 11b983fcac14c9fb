horizon_s: 0.03
margin: 0.7
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.4441
  endstop_contacts: 3
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.458236
  endstop_contacts: 1
  guard_share: 0.006333
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.449606
  endstop_contacts: 1
  guard_share: 0.003044
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.446768
  endstop_contacts: 1
  guard_share: 0.001761
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.444794
  endstop_contacts: 1
  guard_share: 0.000378
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.465811
  endstop_contacts: 0
  guard_share: 0.008806
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.460257
  endstop_contacts: 1
  guard_share: 0.005172
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.452443
  endstop_contacts: 1
  guard_share: 0.002906
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.446896
  endstop_contacts: 1
  guard_share: 0.001006
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.476398
  endstop_contacts: 0
  guard_share: 0.012361
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.466017
  endstop_contacts: 0
  guard_share: 0.007656
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.462257
  endstop_contacts: 1
  guard_share: 0.004644
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.454793
  endstop_contacts: 1
  guard_share: 0.002489
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.501346
  endstop_contacts: 0
  guard_share: 0.023278
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.485723
  endstop_contacts: 0
  guard_share: 0.015139
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.474937
  endstop_contacts: 0
  guard_share: 0.010233
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.468436
  endstop_contacts: 0
  guard_share: 0.006778
  admissible: true
