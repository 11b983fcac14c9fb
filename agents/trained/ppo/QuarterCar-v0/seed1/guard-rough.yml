horizon_s: 0.02
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.796769
  endstop_contacts: 31
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.038075
  endstop_contacts: 17
  guard_share: 0.036311
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.927999
  endstop_contacts: 20
  guard_share: 0.019911
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.873654
  endstop_contacts: 21
  guard_share: 0.0112
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.824072
  endstop_contacts: 24
  guard_share: 0.005644
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.135927
  endstop_contacts: 19
  guard_share: 0.051822
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.020368
  endstop_contacts: 19
  guard_share: 0.031467
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.94171
  endstop_contacts: 20
  guard_share: 0.019667
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.857982
  endstop_contacts: 16
  guard_share: 0.010556
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.267882
  endstop_contacts: 16
  guard_share: 0.070778
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.118364
  endstop_contacts: 18
  guard_share: 0.045822
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 2.041558
  endstop_contacts: 19
  guard_share: 0.031022
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.925086
  endstop_contacts: 18
  guard_share: 0.019133
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.575783
  endstop_contacts: 11
  guard_share: 0.111889
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.438029
  endstop_contacts: 10
  guard_share: 0.082533
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.290345
  endstop_contacts: 13
  guard_share: 0.060178
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.15174
  endstop_contacts: 15
  guard_share: 0.043311
  admissible: true
