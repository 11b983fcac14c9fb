horizon_s: 0.05
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.937957
  endstop_contacts: 128
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.052277
  endstop_contacts: 25
  guard_share: 0.047156
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.999835
  endstop_contacts: 32
  guard_share: 0.034533
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.963091
  endstop_contacts: 51
  guard_share: 0.024244
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.934391
  endstop_contacts: 62
  guard_share: 0.015267
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.164722
  endstop_contacts: 23
  guard_share: 0.057311
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.08417
  endstop_contacts: 23
  guard_share: 0.042378
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 2.025984
  endstop_contacts: 32
  guard_share: 0.031844
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.989991
  endstop_contacts: 37
  guard_share: 0.021356
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.264859
  endstop_contacts: 18
  guard_share: 0.069
  admissible: false
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.191997
  endstop_contacts: 19
  guard_share: 0.051267
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 2.115004
  endstop_contacts: 20
  guard_share: 0.040133
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 2.065449
  endstop_contacts: 34
  guard_share: 0.028889
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.446015
  endstop_contacts: 7
  guard_share: 0.093956
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.375154
  endstop_contacts: 9
  guard_share: 0.074356
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.306477
  endstop_contacts: 12
  guard_share: 0.058533
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.234656
  endstop_contacts: 17
  guard_share: 0.046067
  admissible: false
