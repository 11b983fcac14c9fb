horizon_s: 0.01
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.756979
  endstop_contacts: 125
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.93418
  endstop_contacts: 0
  guard_share: 0.047976
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.794856
  endstop_contacts: 0
  guard_share: 0.032405
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.689058
  endstop_contacts: 0
  guard_share: 0.020595
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.590903
  endstop_contacts: 9
  guard_share: 0.012524
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.05439
  endstop_contacts: 0
  guard_share: 0.045738
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.930095
  endstop_contacts: 0
  guard_share: 0.029643
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.80434
  endstop_contacts: 0
  guard_share: 0.01819
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.698953
  endstop_contacts: 0
  guard_share: 0.010738
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.098
  endstop_contacts: 0
  guard_share: 0.043714
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.984679
  endstop_contacts: 0
  guard_share: 0.027762
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.881787
  endstop_contacts: 0
  guard_share: 0.018143
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.775639
  endstop_contacts: 0
  guard_share: 0.011667
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.162153
  endstop_contacts: 0
  guard_share: 0.047667
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.078884
  endstop_contacts: 0
  guard_share: 0.033357
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.988484
  endstop_contacts: 0
  guard_share: 0.023857
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.915497
  endstop_contacts: 0
  guard_share: 0.017333
  admissible: true
