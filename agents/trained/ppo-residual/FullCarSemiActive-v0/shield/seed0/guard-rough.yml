horizon_s: 0.01
margin: 0.7
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.911406
  endstop_contacts: 25
  guard_share: 0.018211
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.92332
  endstop_contacts: 18
  guard_share: 0.025167
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.912583
  endstop_contacts: 21
  guard_share: 0.012883
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.911406
  endstop_contacts: 25
  guard_share: 0.006217
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.911406
  endstop_contacts: 25
  guard_share: 0.002522
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.979419
  endstop_contacts: 14
  guard_share: 0.038006
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.942436
  endstop_contacts: 16
  guard_share: 0.02615
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.911406
  endstop_contacts: 25
  guard_share: 0.018211
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.911406
  endstop_contacts: 25
  guard_share: 0.010006
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.042929
  endstop_contacts: 7
  guard_share: 0.051083
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.992771
  endstop_contacts: 9
  guard_share: 0.0363
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.964836
  endstop_contacts: 18
  guard_share: 0.026878
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.94188
  endstop_contacts: 20
  guard_share: 0.020067
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.143548
  endstop_contacts: 2
  guard_share: 0.0792
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.099844
  endstop_contacts: 4
  guard_share: 0.061111
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.059131
  endstop_contacts: 3
  guard_share: 0.047533
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.02672
  endstop_contacts: 8
  guard_share: 0.037128
  admissible: true
