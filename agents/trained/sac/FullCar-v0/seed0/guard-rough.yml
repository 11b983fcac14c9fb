horizon_s: 0.01
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.065096
  endstop_contacts: 46
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.107668
  endstop_contacts: 15
  guard_share: 0.016094
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.093679
  endstop_contacts: 18
  guard_share: 0.008789
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.07946
  endstop_contacts: 19
  guard_share: 0.004511
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.073071
  endstop_contacts: 27
  guard_share: 0.002233
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.126327
  endstop_contacts: 10
  guard_share: 0.023617
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.109542
  endstop_contacts: 13
  guard_share: 0.014217
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.094267
  endstop_contacts: 16
  guard_share: 0.008306
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.081615
  endstop_contacts: 18
  guard_share: 0.004489
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.151376
  endstop_contacts: 8
  guard_share: 0.034206
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.129128
  endstop_contacts: 8
  guard_share: 0.021706
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.113228
  endstop_contacts: 12
  guard_share: 0.013772
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.096863
  endstop_contacts: 15
  guard_share: 0.008422
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.210753
  endstop_contacts: 6
  guard_share: 0.060033
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.181863
  endstop_contacts: 7
  guard_share: 0.042444
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.158548
  endstop_contacts: 8
  guard_share: 0.029833
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.134806
  endstop_contacts: 9
  guard_share: 0.021039
  admissible: true
