# PPO hyperparameters, rl-baselines3-zoo format, keyed by env id. One setting for every env,
# not tuned per env (a 2-core CPU budget): small MLPs on a 4-step observation history (the
# sensor observation is partial, as it is for the LQG), observations and rewards normalised
# (VecNormalize), a 0.5 s discount horizon (gamma 0.98: ride comfort is a short-horizon
# objective). Timesteps: 600k (about 3 min with one torch thread on this machine, with the
# validation-suite scoring), three seeds per env in the shipped runs.
# log_std_init -1 (initial action std 0.37 instead of SB3's 1.0): with std 1 the clipped
# Gaussian actions are mostly ±1, bang-bang forces that drive the suspension into its
# end-stops, and the policies kept hitting them. Measured on the validation suite, seed 0
# (agents/trained/ablations/ppo_log_std_init_0/ keeps the std-1 curves): QuarterCar-v0 with
# std 1 scored a_w 1.01-1.37 m/s² with 3-54 end-stop contacts at every evaluation to 600k
# steps; with std 0.37, 0.73 m/s² and no contact from 30k steps on (300k steps).

# env_wrapper: the 4-step observation history is an env wrapper (not zoo's frame_stack), so
# `python -m rl_zoo3.train -conf` this file builds the same pipeline as suspension-bench train:
# history, then VecNormalize.

suspension/TractorCabin-v0:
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
    speed_kmh: [2.0, 18.0]
    road_classes: [A, B, C, D, E, F]
    randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}
    reward_weights: {endstop: 0}
  cost_limit: 0.1

suspension/Macpherson-v0:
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

suspension/QuarterCarSemiActive-v0:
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

suspension/FullCar-v0:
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

suspension/FullCarSemiActive-v0:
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
