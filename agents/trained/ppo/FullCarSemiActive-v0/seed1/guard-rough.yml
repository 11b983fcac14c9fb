horizon_s: 0.03
margin: 0.7
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.972566
  endstop_contacts: 163
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 1.023383
  endstop_contacts: 33
  guard_share: 0.026872
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 1.002056
  endstop_contacts: 43
  guard_share: 0.017017
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.987393
  endstop_contacts: 48
  guard_share: 0.010711
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.975171
  endstop_contacts: 76
  guard_share: 0.006578
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.062543
  endstop_contacts: 24
  guard_share: 0.036811
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 1.035578
  endstop_contacts: 30
  guard_share: 0.024833
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 1.01294
  endstop_contacts: 39
  guard_share: 0.016089
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.000954
  endstop_contacts: 51
  guard_share: 0.010833
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.099894
  endstop_contacts: 12
  guard_share: 0.048844
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.069814
  endstop_contacts: 22
  guard_share: 0.034039
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 1.046039
  endstop_contacts: 25
  guard_share: 0.023778
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 1.028955
  endstop_contacts: 37
  guard_share: 0.016644
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.176041
  endstop_contacts: 5
  guard_share: 0.078744
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.144657
  endstop_contacts: 8
  guard_share: 0.058939
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.109603
  endstop_contacts: 10
  guard_share: 0.043683
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.086034
  endstop_contacts: 13
  guard_share: 0.033172
  admissible: true
