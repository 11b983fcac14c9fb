horizon_s: 0.01
margin: 0.9
tuned_on: validation
rule: 'baselines.guard_tuning.choose: the lightest admissible setting'
grid:
- horizon_s: null
  margin: null
  mean_a_w: 0.649307
  endstop_contacts: 5
  guard_share: 0.0
  admissible: false
- horizon_s: 0.01
  margin: 0.6
  mean_a_w: 0.724509
  endstop_contacts: 0
  guard_share: 0.01219
  admissible: true
- horizon_s: 0.01
  margin: 0.7
  mean_a_w: 0.669933
  endstop_contacts: 0
  guard_share: 0.00519
  admissible: true
- horizon_s: 0.01
  margin: 0.8
  mean_a_w: 0.660864
  endstop_contacts: 0
  guard_share: 0.002024
  admissible: true
- horizon_s: 0.01
  margin: 0.9
  mean_a_w: 0.652146
  endstop_contacts: 0
  guard_share: 0.000571
  admissible: true
- horizon_s: 0.02
  margin: 0.6
  mean_a_w: 0.749104
  endstop_contacts: 0
  guard_share: 0.009929
  admissible: true
- horizon_s: 0.02
  margin: 0.7
  mean_a_w: 0.688397
  endstop_contacts: 0
  guard_share: 0.00419
  admissible: true
- horizon_s: 0.02
  margin: 0.8
  mean_a_w: 0.666413
  endstop_contacts: 0
  guard_share: 0.00181
  admissible: true
- horizon_s: 0.02
  margin: 0.9
  mean_a_w: 0.651906
  endstop_contacts: 0
  guard_share: 0.0005
  admissible: true
- horizon_s: 0.03
  margin: 0.6
  mean_a_w: 0.786568
  endstop_contacts: 0
  guard_share: 0.00919
  admissible: true
- horizon_s: 0.03
  margin: 0.7
  mean_a_w: 0.715762
  endstop_contacts: 0
  guard_share: 0.004452
  admissible: true
- horizon_s: 0.03
  margin: 0.8
  mean_a_w: 0.677776
  endstop_contacts: 0
  guard_share: 0.002524
  admissible: true
- horizon_s: 0.03
  margin: 0.9
  mean_a_w: 0.656865
  endstop_contacts: 0
  guard_share: 0.000667
  admissible: true
- horizon_s: 0.05
  margin: 0.6
  mean_a_w: 0.848473
  endstop_contacts: 0
  guard_share: 0.01319
  admissible: true
- horizon_s: 0.05
  margin: 0.7
  mean_a_w: 0.779953
  endstop_contacts: 0
  guard_share: 0.0075
  admissible: true
- horizon_s: 0.05
  margin: 0.8
  mean_a_w: 0.721141
  endstop_contacts: 0
  guard_share: 0.004048
  admissible: true
- horizon_s: 0.05
  margin: 0.9
  mean_a_w: 0.679621
  endstop_contacts: 0
  guard_share: 0.002048
  admissible: true
