horizon_s: 0.05
margin: 0.8
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 1.983588
  endstop_contacts: 149
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 2.045095
  endstop_contacts: 28
  guard_share: 0.043333
  admissible: false
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 2.011471
  endstop_contacts: 39
  guard_share: 0.030067
  admissible: false
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 1.978046
  endstop_contacts: 53
  guard_share: 0.022533
  admissible: false
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 1.940805
  endstop_contacts: 71
  guard_share: 0.015556
  admissible: false
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 2.128277
  endstop_contacts: 25
  guard_share: 0.053733
  admissible: false
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 2.074915
  endstop_contacts: 24
  guard_share: 0.038733
  admissible: false
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 2.014831
  endstop_contacts: 30
  guard_share: 0.027822
  admissible: false
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 1.98872
  endstop_contacts: 48
  guard_share: 0.021
  admissible: false
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 2.219613
  endstop_contacts: 20
  guard_share: 0.065489
  admissible: false
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 2.142497
  endstop_contacts: 19
  guard_share: 0.048133
  admissible: false
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 2.083029
  endstop_contacts: 26
  guard_share: 0.036689
  admissible: false
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 2.044971
  endstop_contacts: 31
  guard_share: 0.027711
  admissible: false
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 2.385329
  endstop_contacts: 9
  guard_share: 0.093444
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 2.306904
  endstop_contacts: 14
  guard_share: 0.071733
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 2.243825
  endstop_contacts: 16
  guard_share: 0.056222
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 2.181255
  endstop_contacts: 20
  guard_share: 0.0446
  admissible: false
