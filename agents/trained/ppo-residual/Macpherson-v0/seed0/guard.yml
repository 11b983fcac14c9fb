horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.620648
  endstop_contacts: 109
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.628774
  endstop_contacts: 112
  guard_share: 0.015956
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.62641
  endstop_contacts: 113
  guard_share: 0.010289
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.624512
  endstop_contacts: 109
  guard_share: 0.007237
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.624019
  endstop_contacts: 110
  guard_share: 0.005141
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.631568
  endstop_contacts: 110
  guard_share: 0.019644
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.628105
  endstop_contacts: 110
  guard_share: 0.013163
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.625881
  endstop_contacts: 112
  guard_share: 0.009022
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.62463
  endstop_contacts: 113
  guard_share: 0.006793
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.63778
  endstop_contacts: 108
  guard_share: 0.025948
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.631671
  endstop_contacts: 114
  guard_share: 0.016956
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.627903
  endstop_contacts: 109
  guard_share: 0.011874
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.625591
  endstop_contacts: 111
  guard_share: 0.00883
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.64995
  endstop_contacts: 102
  guard_share: 0.042385
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.641848
  endstop_contacts: 105
  guard_share: 0.028874
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.635275
  endstop_contacts: 106
  guard_share: 0.020615
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.631122
  endstop_contacts: 110
  guard_share: 0.014867
  admissible: true
