horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.845699
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.882023
  endstop_contacts: 0
  guard_share: 0.005911
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.867522
  endstop_contacts: 0
  guard_share: 0.003489
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.852581
  endstop_contacts: 0
  guard_share: 0.000911
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.850944
  endstop_contacts: 0
  guard_share: 0.0004
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.926654
  endstop_contacts: 0
  guard_share: 0.009667
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.889493
  endstop_contacts: 0
  guard_share: 0.005533
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.871017
  endstop_contacts: 0
  guard_share: 0.002556
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.860692
  endstop_contacts: 0
  guard_share: 0.001089
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.967625
  endstop_contacts: 0
  guard_share: 0.014733
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.929721
  endstop_contacts: 0
  guard_share: 0.0092
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.903186
  endstop_contacts: 0
  guard_share: 0.005378
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.884272
  endstop_contacts: 0
  guard_share: 0.003089
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.048863
  endstop_contacts: 0
  guard_share: 0.0282
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.006935
  endstop_contacts: 0
  guard_share: 0.018378
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.971342
  endstop_contacts: 0
  guard_share: 0.012644
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.936698
  endstop_contacts: 0
  guard_share: 0.008467
  admissible: true
