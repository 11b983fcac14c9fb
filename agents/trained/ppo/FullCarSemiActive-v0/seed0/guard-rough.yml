horizon_s: 0.02
margin: 0.6
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.985941
  endstop_contacts: 144
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.034779
  endstop_contacts: 27
  guard_share: 0.025639
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.014168
  endstop_contacts: 39
  guard_share: 0.01625
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.998421
  endstop_contacts: 53
  guard_share: 0.009933
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.991295
  endstop_contacts: 71
  guard_share: 0.005811
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.071861
  endstop_contacts: 19
  guard_share: 0.035517
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.047371
  endstop_contacts: 26
  guard_share: 0.023594
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.025396
  endstop_contacts: 31
  guard_share: 0.015322
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.00984
  endstop_contacts: 46
  guard_share: 0.0097
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.107784
  endstop_contacts: 10
  guard_share: 0.047806
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.079812
  endstop_contacts: 19
  guard_share: 0.032978
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.055055
  endstop_contacts: 25
  guard_share: 0.022683
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.037434
  endstop_contacts: 33
  guard_share: 0.015389
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.181467
  endstop_contacts: 6
  guard_share: 0.077561
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.150548
  endstop_contacts: 12
  guard_share: 0.057694
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.116601
  endstop_contacts: 11
  guard_share: 0.042706
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.092024
  endstop_contacts: 13
  guard_share: 0.031822
  admissible: true
