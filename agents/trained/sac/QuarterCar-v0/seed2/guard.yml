horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.692977
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.875598
  endstop_contacts: 0
  guard_share: 0.014422
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.814862
  endstop_contacts: 0
  guard_share: 0.007156
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.700165
  endstop_contacts: 0
  guard_share: 0.000822
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.695442
  endstop_contacts: 0
  guard_share: 0.000244
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.904793
  endstop_contacts: 0
  guard_share: 0.016089
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.83997
  endstop_contacts: 0
  guard_share: 0.008933
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.709705
  endstop_contacts: 0
  guard_share: 0.001511
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.701466
  endstop_contacts: 0
  guard_share: 0.000644
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.965367
  endstop_contacts: 0
  guard_share: 0.022689
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.888639
  endstop_contacts: 0
  guard_share: 0.012911
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.778074
  endstop_contacts: 0
  guard_share: 0.0048
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.714041
  endstop_contacts: 0
  guard_share: 0.001444
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.120943
  endstop_contacts: 0
  guard_share: 0.041622
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.03695
  endstop_contacts: 0
  guard_share: 0.026467
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.917432
  endstop_contacts: 0
  guard_share: 0.014511
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.781135
  endstop_contacts: 0
  guard_share: 0.006378
  admissible: true
