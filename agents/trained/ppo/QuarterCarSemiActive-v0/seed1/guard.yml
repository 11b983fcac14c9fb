horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.91717
  endstop_contacts: 7
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.960635
  endstop_contacts: 0
  guard_share: 0.007778
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.945096
  endstop_contacts: 0
  guard_share: 0.0048
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.934224
  endstop_contacts: 0
  guard_share: 0.003111
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.923551
  endstop_contacts: 0
  guard_share: 0.001978
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.985664
  endstop_contacts: 0
  guard_share: 0.010978
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.963394
  endstop_contacts: 0
  guard_share: 0.006533
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.950173
  endstop_contacts: 0
  guard_share: 0.004378
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.934949
  endstop_contacts: 0
  guard_share: 0.002889
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.017599
  endstop_contacts: 0
  guard_share: 0.015778
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.991548
  endstop_contacts: 0
  guard_share: 0.009956
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.968781
  endstop_contacts: 0
  guard_share: 0.006111
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.949008
  endstop_contacts: 0
  guard_share: 0.004222
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.097611
  endstop_contacts: 0
  guard_share: 0.029
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.049085
  endstop_contacts: 0
  guard_share: 0.018667
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.017858
  endstop_contacts: 0
  guard_share: 0.013044
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.993015
  endstop_contacts: 0
  guard_share: 0.009089
  admissible: true
