# PPO hyperparameters, rl-baselines3-zoo format, keyed by env id. One setting for every env
# but the timesteps, not tuned per env (a 2-core CPU budget): small MLPs on a 4-step
# observation history (the sensor observation is partial, as it is for the LQG), observations
# and rewards normalised (VecNormalize), a 0.5 s discount horizon (gamma 0.98: ride comfort
# is a short-horizon objective). Timesteps: below (after the training distribution); three
# seeds per env in the shipped runs.
# log_std_init -1 (initial action std 0.37 instead of SB3's 1.0): with std 1 the clipped
# Gaussian actions are mostly ±1, bang-bang forces that drive the suspension into its
# end-stops, and the policies kept hitting them. Measured on the validation suite, seed 0
# (agents/trained/ablations/ppo_log_std_init_0/ keeps the std-1 curves): QuarterCar-v0 with
# std 1 scored a_w 1.01-1.37 m/s² with 3-54 end-stop contacts at every evaluation to 600k
# steps; with std 0.37, 0.73 m/s² and no contact from 30k steps on (300k steps).

# The training distribution (env_kwargs; agents.leaderboard.scoring_env_kwargs drops
# speed_kmh, road_classes and randomize when a run is scored, so it is ranked on the suites'
# own roads and the nominal vehicle): speeds beyond every suite's range, so that the
# generalisation shift's unseen speed (agents/generalisation.py: tractor 15, Macpherson 90,
# cars 120 km/h) lies inside (tractor 2-18 km/h against the suites' 5 and 10; Macpherson
# 40-100 against 60; cars 20-130 against 40 and 80), the random ISO 8608 classes one rougher
# than the suites' (tractor A-F, the others A-E: the rougher-road shift is inside too), every
# mass, stiffness and damping parameter drawn within ±10 % per episode (the Macpherson
# definition has no damping field: its CVD is the device), the default sensor noise (1).
#
# The end-stop is a constraint (cost_limit, agents/constrained.py: PID-Lagrangian, default
# gains), in contacts per 10 s episode. On this distribution, on today's roads, the end-stop
# reference touches the stops 0 times per episode on the tractor, 0.545 on the quarter cars,
# 1.02 on the full cars (none on classes A-D; 2.80 and 5.27 per class-E episode) and 4.49 on
# Macpherson (the hardest CVD; 1.59 per class-D and 21.5 per class-E episode): 1024 episodes
# per env, endstop_reference_metrics() of gym.make_vec(env_id, num_envs=64, **env_kwargs)
# reset with seed 10000 + 64 k for k < 16; and 0 on every suite but Macpherson's. The limit
# is 0.1 (one contact per 100 s of driving, the small positive floor where the reference has
# none: with 0 the multiplier could never fall) and 2.0 on Macpherson. The reward's own
# end-stop term is 0 (reward_weights): the multiplier prices the contacts, and a fixed charge
# besides it would keep pricing them once the limit holds. Pilot (seed 0,
# QuarterCarSemiActive-v0, 100k steps, limit 0.1): validation a_w 0.965 m/s² and 7 contacts
# with the term at 0, 0.967 and 7 with it at 10 (λ 52 and 51): no worse without it.
#
# Why the limits stay (issue 21: seed 0, 300k steps, today's roads; the curves are in
# agents/trained/ablations/ppo_cost_limit_*/ and ppo_lambda_max_30/). λ does not settle
# (96-206 at the end) because the policies' own contact rate on this distribution stays at 4-7
# per episode (the mean training-episode cost over the last 20 updates of λ), above every
# limit tried; a limit the reference itself meets on this distribution (its rate) changed
# neither that rate nor the policy kept on validation:
# - QuarterCarSemiActive-v0, limit 0.1 / 0.55 (the reference's rate) / 1.0: validation a_w
#   0.9406 / 0.9388 / 0.9380 m/s² with 8 / 8 / 9 contacts (reference 0), all kept at 60k;
#   λ at the end 136 / 131 / 123, training cost 3.96 / 4.48 / 4.92;
# - FullCarSemiActive-v0, 0.1 / 1.0 (the reference's rate): 0.5162 / 0.5159, no contact, kept
#   at 30k; λ 170 / 135;
# - TractorCabin-v0, 0.1 / 1.0: 0.6682 / 0.6679, no contact, kept at 30k; λ 206 / 169;
# - Macpherson-v0, 2.0 / 4.5 (the reference's rate): 0.7000 with 160 contacts / 0.6606 with 182
#   (the bar: 114), both inadmissible, kept at 300k; λ 180 / 96, training cost 6.89 / 7.34.
#   2.0 stays: the fewer contacts (the bar is on contacts, a_w only ranks admissible rows).
# Capping λ at 30 (lambda_max: the comfort term keeps a share of the objective) kept the same
# early policies (QuarterCarSemiActive-v0 0.9406 with 8, FullCarSemiActive-v0 0.5162,
# TractorCabin-v0 0.6681) and Macpherson-v0 0.6835 with 171; none better later.

# Timesteps: 600k on QuarterCar-v0, 300k on the others (the round's budget). Issue 21 trained
# every run on today's roads two at a time on a shared 2-core machine: 4.6-9.9 min per 600k
# run, 1.4-10.5 min per 300k run (3.7k steps/s quiet, under 500 beside two test suites,
# validation scorings included). The kept policies came at 420k-540k on QuarterCar-v0, at the
# last scoring (300k) on FullCar-v0 (still improving: more steps is the next thing to measure
# there) and at 30k-60k on FullCarSemiActive-v0 and on two of the tractor's three seeds, where
# comfort got worse as λ rose (evaluations.npz).

# Residual runs (agents/residual.py; agents/trained/ppo-residual/): these entries with
# `--params "residual:{controller: NAME, scale: S}"`, 200k steps (QuarterCar-v0's on the
# passive car 400k, on classes C-E), and per env the cost limit and comfort weighting each
# run's config.yml records (docs/training.md, "Residual agents", has the table and the
# measurements behind it). A shielded run (agents/shield.py) adds `shield: {horizon_s: T,
# margin: M}`: trained and scored through the end-stop guard at that setting.

# env_wrapper: the 4-step observation history is an env wrapper (not zoo's frame_stack), so
# `python -m rl_zoo3.train -conf` this file builds the same pipeline as suspension-bench train:
# history, then VecNormalize.

suspension/TractorCabin-v0:
  n_timesteps: 300000  # the round's budget (see the header)
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch: [64, 64]
    log_std_init: -1.0
  env_kwargs:
    speed_kmh: [2.0, 18.0]
    road_classes: [A, B, C, D, E, F]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1

suspension/Macpherson-v0:
  n_timesteps: 300000  # the round's budget (see the header)
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch: [64, 64]
    log_std_init: -1.0
  env_kwargs:
    speed_kmh: [40.0, 100.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 2.0

suspension/QuarterCar-v0:
  n_timesteps: 600000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch: [64, 64]
    log_std_init: -1.0
  env_kwargs:
    speed_kmh: [20.0, 130.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1

# The preview car (issue 23): QuarterCar-v0's setting on its look-ahead observation (speed and
# the road 0.5-5 m ahead, in the 4-step history too), one seed, 300k steps (the round's budget).
suspension/QuarterCarPreview-v0:
  n_timesteps: 300000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch: [64, 64]
    log_std_init: -1.0
  env_kwargs:
    speed_kmh: [20.0, 130.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1

suspension/QuarterCarSemiActive-v0:
  n_timesteps: 300000  # the round's budget (see the header)
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch: [64, 64]
    log_std_init: -1.0
  env_kwargs:
    speed_kmh: [20.0, 130.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1

suspension/FullCar-v0:
  n_timesteps: 300000  # the round's budget (see the header)
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch: [64, 64]
    log_std_init: -1.0
  env_kwargs:
    speed_kmh: [20.0, 130.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1

suspension/FullCarSemiActive-v0:
  n_timesteps: 300000  # the round's budget (see the header)
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch: [64, 64]
    log_std_init: -1.0
  env_kwargs:
    speed_kmh: [20.0, 130.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1

# FullCarPreview-v0: FullCar-v0's setting on the preview observation (issue 23; not trained
# here: only PPO on QuarterCarPreview-v0 ships, seed 0).
suspension/FullCarPreview-v0:
  n_timesteps: 300000  # the round's budget (see the header)
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 0.0003
  ent_coef: 0.0
  clip_range: 0.2
  policy_kwargs:
    net_arch: [64, 64]
    log_std_init: -1.0
  env_kwargs:
    speed_kmh: [20.0, 130.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1
