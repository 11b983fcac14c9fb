horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.784219
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.003464
  endstop_contacts: 0
  guard_share: 0.0134
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.90718
  endstop_contacts: 0
  guard_share: 0.005689
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.877385
  endstop_contacts: 0
  guard_share: 0.002222
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.792358
  endstop_contacts: 0
  guard_share: 0.000244
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.051222
  endstop_contacts: 0
  guard_share: 0.017889
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.9286
  endstop_contacts: 0
  guard_share: 0.007222
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.91659
  endstop_contacts: 0
  guard_share: 0.004356
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.798798
  endstop_contacts: 0
  guard_share: 0.000622
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.110179
  endstop_contacts: 0
  guard_share: 0.024933
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.998329
  endstop_contacts: 0
  guard_share: 0.011756
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.962295
  endstop_contacts: 0
  guard_share: 0.007156
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.821739
  endstop_contacts: 0
  guard_share: 0.001689
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.265788
  endstop_contacts: 0
  guard_share: 0.044622
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.185311
  endstop_contacts: 0
  guard_share: 0.028933
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.089076
  endstop_contacts: 0
  guard_share: 0.017044
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.997977
  endstop_contacts: 0
  guard_share: 0.009733
  admissible: true
