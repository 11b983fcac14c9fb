# SAC hyperparameters, rl-baselines3-zoo format, keyed by env id. One setting for every env,
# not tuned per env (see ppo.yml). SAC is bound by its gradient steps on this 2-core CPU
# (~165 env steps/s at one gradient step per env step): 8 envs of the batched core with 2
# gradient steps per 8 transitions (an update-to-data ratio of 1/4) run at ~660 steps/s, so
# 150k timesteps take about 4 min; the replay buffer holds the whole run.

# The training distribution (env_kwargs), the constraint (cost_limit) and the end-stop
# reward weight are ppo.yml's, for the reasons given there.

# Issue 21: seed 0 trained with this file's command (150k steps, the constraint, the training
# distribution) on QuarterCar-v0 and FullCar-v0 took 14-15 min per run beside other work (about
# 170 steps/s) and was still improving when it ended: validation a_w 0.7190 m/s² (kept at 150k;
# 0.80 at 120k) and 0.5268 (kept at 120k; at 150k 0.50 with 41-45 contacts, λ 45), against the
# shipped unconstrained runs' best seeds 0.674 and 0.263. So the shipped SAC runs stay the
# previous round's (their command now trains another run); these two curves are in
# agents/trained/ablations/sac_constrained_150k/. Longer runs are the next thing to measure.

# env_wrapper: the 4-step observation history is an env wrapper (not zoo's frame_stack), so
# `python -m rl_zoo3.train -conf` this file builds the same pipeline as suspension-bench train:
# history, then VecNormalize.

suspension/TractorCabin-v0:
  n_timesteps: 150000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  learning_starts: 1000
  buffer_size: 150000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 2
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs:
    speed_kmh: [2.0, 18.0]
    road_classes: [A, B, C, D, E, F]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1

suspension/Macpherson-v0:
  n_timesteps: 150000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  learning_starts: 1000
  buffer_size: 150000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 2
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs:
    speed_kmh: [40.0, 100.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 2.0

suspension/QuarterCar-v0:
  n_timesteps: 150000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  learning_starts: 1000
  buffer_size: 150000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 2
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs:
    speed_kmh: [20.0, 130.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1

suspension/QuarterCarSemiActive-v0:
  n_timesteps: 150000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  learning_starts: 1000
  buffer_size: 150000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 2
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs:
    speed_kmh: [20.0, 130.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1

suspension/FullCar-v0:
  n_timesteps: 150000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  learning_starts: 1000
  buffer_size: 150000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 2
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs:
    speed_kmh: [20.0, 130.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1

suspension/FullCarSemiActive-v0:
  n_timesteps: 150000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  learning_starts: 1000
  buffer_size: 150000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 2
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs:
    speed_kmh: [20.0, 130.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1

# QuarterCarPreview-v0: QuarterCar-v0's setting on the preview observation (issue 23; not trained
# here: only PPO on QuarterCarPreview-v0 ships, seed 0).
suspension/QuarterCarPreview-v0:
  n_timesteps: 150000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  learning_starts: 1000
  buffer_size: 150000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 2
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs:
    speed_kmh: [20.0, 130.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1

# FullCarPreview-v0: FullCar-v0's setting on the preview observation (issue 23; not trained
# here: only PPO on QuarterCarPreview-v0 ships, seed 0).
suspension/FullCarPreview-v0:
  n_timesteps: 150000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  env_wrapper:
  - suspension_env.wrappers.ObservationHistory:
      n_frames: 4
  learning_starts: 1000
  buffer_size: 150000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 2
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs:
    speed_kmh: [20.0, 130.0]
    road_classes: [A, B, C, D, E]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1
