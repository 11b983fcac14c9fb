horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.917942
  endstop_contacts: 17
  guard_share: 0.017928
  admissible: true
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.935728
  endstop_contacts: 13
  guard_share: 0.025006
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.922228
  endstop_contacts: 23
  guard_share: 0.012889
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.917942
  endstop_contacts: 17
  guard_share: 0.006072
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.917942
  endstop_contacts: 17
  guard_share: 0.002472
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.987667
  endstop_contacts: 7
  guard_share: 0.036956
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.945224
  endstop_contacts: 15
  guard_share: 0.025872
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.917942
  endstop_contacts: 17
  guard_share: 0.017928
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.917942
  endstop_contacts: 17
  guard_share: 0.010017
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.047536
  endstop_contacts: 4
  guard_share: 0.049422
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.004949
  endstop_contacts: 10
  guard_share: 0.036256
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.968624
  endstop_contacts: 15
  guard_share: 0.026461
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.942471
  endstop_contacts: 20
  guard_share: 0.019656
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.153513
  endstop_contacts: 2
  guard_share: 0.078094
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.105031
  endstop_contacts: 3
  guard_share: 0.059739
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.064079
  endstop_contacts: 5
  guard_share: 0.047183
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.034423
  endstop_contacts: 9
  guard_share: 0.037122
  admissible: true
