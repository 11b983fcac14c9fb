horizon_s: 0.03
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.948197
  endstop_contacts: 23
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.061522
  endstop_contacts: 14
  guard_share: 0.0222
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 2.019881
  endstop_contacts: 16
  guard_share: 0.013378
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.984437
  endstop_contacts: 18
  guard_share: 0.007333
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.965591
  endstop_contacts: 18
  guard_share: 0.003933
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.106047
  endstop_contacts: 15
  guard_share: 0.032711
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.057979
  endstop_contacts: 16
  guard_share: 0.0206
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 2.016746
  endstop_contacts: 17
  guard_share: 0.012467
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.987879
  endstop_contacts: 17
  guard_share: 0.007422
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.17768
  endstop_contacts: 14
  guard_share: 0.047689
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.11066
  endstop_contacts: 14
  guard_share: 0.030889
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 2.062577
  endstop_contacts: 13
  guard_share: 0.0198
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 2.018111
  endstop_contacts: 16
  guard_share: 0.012711
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.361383
  endstop_contacts: 11
  guard_share: 0.0826
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.261808
  endstop_contacts: 13
  guard_share: 0.058044
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.187808
  endstop_contacts: 12
  guard_share: 0.041689
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.130932
  endstop_contacts: 12
  guard_share: 0.030756
  admissible: true
