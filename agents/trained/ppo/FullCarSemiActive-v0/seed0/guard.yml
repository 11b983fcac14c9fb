horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.516195
  endstop_contacts: 0
  guard_share: 0.0
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.52584
  endstop_contacts: 0
  guard_share: 0.003544
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.520421
  endstop_contacts: 0
  guard_share: 0.001828
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.517105
  endstop_contacts: 0
  guard_share: 0.000894
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.516243
  endstop_contacts: 0
  guard_share: 0.000283
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.532406
  endstop_contacts: 0
  guard_share: 0.00505
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.524678
  endstop_contacts: 0
  guard_share: 0.002528
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.518808
  endstop_contacts: 0
  guard_share: 0.001233
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.516666
  endstop_contacts: 0
  guard_share: 0.000533
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.541182
  endstop_contacts: 0
  guard_share: 0.007656
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.52992
  endstop_contacts: 0
  guard_share: 0.003906
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.523297
  endstop_contacts: 0
  guard_share: 0.00195
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.518412
  endstop_contacts: 0
  guard_share: 0.000817
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.562957
  endstop_contacts: 0
  guard_share: 0.016606
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.551184
  endstop_contacts: 0
  guard_share: 0.009694
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.538904
  endstop_contacts: 0
  guard_share: 0.005711
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.528718
  endstop_contacts: 0
  guard_share: 0.003044
  admissible: true
