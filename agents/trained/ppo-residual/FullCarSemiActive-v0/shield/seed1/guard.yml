horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: nominal
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.446648
  endstop_contacts: 0
  guard_share: 0.001022
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.456413
  endstop_contacts: 0
  guard_share: 0.002917
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.44801
  endstop_contacts: 0
  guard_share: 0.000894
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.446648
  endstop_contacts: 0
  guard_share: 0.000111
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.446648
  endstop_contacts: 0
  guard_share: 6.0e-06
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.470539
  endstop_contacts: 0
  guard_share: 0.005772
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.454752
  endstop_contacts: 0
  guard_share: 0.002644
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.446648
  endstop_contacts: 0
  guard_share: 0.001022
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.446648
  endstop_contacts: 0
  guard_share: 0.000344
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.487359
  endstop_contacts: 0
  guard_share: 0.009628
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.469043
  endstop_contacts: 0
  guard_share: 0.005356
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.459782
  endstop_contacts: 0
  guard_share: 0.002883
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.451809
  endstop_contacts: 0
  guard_share: 0.001489
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.522521
  endstop_contacts: 0
  guard_share: 0.021278
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.50575
  endstop_contacts: 0
  guard_share: 0.013456
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.484765
  endstop_contacts: 0
  guard_share: 0.008633
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.472852
  endstop_contacts: 0
  guard_share: 0.0057
  admissible: true
