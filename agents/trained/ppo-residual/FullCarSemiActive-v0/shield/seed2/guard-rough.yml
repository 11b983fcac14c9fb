horizon_s: 0.01
margin: 0.7
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.919151
  endstop_contacts: 24
  guard_share: 0.017739
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.926065
  endstop_contacts: 18
  guard_share: 0.024922
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.918783
  endstop_contacts: 23
  guard_share: 0.013089
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.919151
  endstop_contacts: 24
  guard_share: 0.006089
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.919151
  endstop_contacts: 24
  guard_share: 0.002528
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.988372
  endstop_contacts: 12
  guard_share: 0.037711
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.947671
  endstop_contacts: 16
  guard_share: 0.0258
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.919151
  endstop_contacts: 24
  guard_share: 0.017739
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.919151
  endstop_contacts: 24
  guard_share: 0.009928
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.048497
  endstop_contacts: 7
  guard_share: 0.050578
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.001768
  endstop_contacts: 8
  guard_share: 0.036311
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.971733
  endstop_contacts: 12
  guard_share: 0.026506
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.944472
  endstop_contacts: 19
  guard_share: 0.019933
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.149239
  endstop_contacts: 3
  guard_share: 0.078961
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.101271
  endstop_contacts: 4
  guard_share: 0.060711
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.064733
  endstop_contacts: 7
  guard_share: 0.047239
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.031984
  endstop_contacts: 12
  guard_share: 0.037367
  admissible: true
