horizon_s: 0.03
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.64831
  endstop_contacts: 3
  guard_share: 0.024952
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.023671
  endstop_contacts: 1
  guard_share: 0.060119
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.828463
  endstop_contacts: 1
  guard_share: 0.040952
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.64831
  endstop_contacts: 3
  guard_share: 0.024952
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.64831
  endstop_contacts: 3
  guard_share: 0.004976
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.127562
  endstop_contacts: 0
  guard_share: 0.058786
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.009873
  endstop_contacts: 0
  guard_share: 0.043
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.858395
  endstop_contacts: 0
  guard_share: 0.02931
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.675865
  endstop_contacts: 1
  guard_share: 0.013333
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.147162
  endstop_contacts: 0
  guard_share: 0.053024
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.044397
  endstop_contacts: 0
  guard_share: 0.03919
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.946118
  endstop_contacts: 0
  guard_share: 0.03069
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.819721
  endstop_contacts: 0
  guard_share: 0.019738
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.179068
  endstop_contacts: 0
  guard_share: 0.055833
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.094165
  endstop_contacts: 0
  guard_share: 0.042405
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.01195
  endstop_contacts: 0
  guard_share: 0.034571
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.919381
  endstop_contacts: 0
  guard_share: 0.026762
  admissible: true
