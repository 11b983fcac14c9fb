horizon_s: 0.01
margin: 0.9
tuned_on: validation
shift: rougher_road
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.951019
  endstop_contacts: 24
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.983157
  endstop_contacts: 13
  guard_share: 0.013533
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.96882
  endstop_contacts: 13
  guard_share: 0.006983
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.960175
  endstop_contacts: 15
  guard_share: 0.003422
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.955236
  endstop_contacts: 16
  guard_share: 0.001461
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 1.005483
  endstop_contacts: 10
  guard_share: 0.021506
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.983947
  endstop_contacts: 11
  guard_share: 0.012167
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.972538
  endstop_contacts: 12
  guard_share: 0.006817
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.963101
  endstop_contacts: 15
  guard_share: 0.003506
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 1.038259
  endstop_contacts: 8
  guard_share: 0.032917
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 1.007381
  endstop_contacts: 9
  guard_share: 0.020178
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.989597
  endstop_contacts: 9
  guard_share: 0.012233
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.976418
  endstop_contacts: 11
  guard_share: 0.007344
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 1.111471
  endstop_contacts: 6
  guard_share: 0.060761
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 1.074455
  endstop_contacts: 7
  guard_share: 0.042489
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 1.041742
  endstop_contacts: 7
  guard_share: 0.029206
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 1.017997
  endstop_contacts: 9
  guard_share: 0.020367
  admissible: true
