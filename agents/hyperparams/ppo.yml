# PPO hyperparameters, rl-baselines3-zoo format, keyed by env id. One setting for every env,
# not tuned per env (a 2-core CPU budget): small MLPs on a 4-step observation history (the
# sensor observation is partial, as it is for the LQG), observations and rewards normalised
# (VecNormalize), a 0.5 s discount horizon (gamma 0.98: ride comfort is a short-horizon
# objective). Timesteps: 600k (about 2 min at ~4.8k steps/s with one torch thread on this
# machine, plus the validation-suite scoring), three seeds per env in the shipped runs.

suspension/TractorCabin-v0:
  n_timesteps: 600000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  frame_stack: 4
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
  env_kwargs: {}

suspension/Macpherson-v0:
  n_timesteps: 600000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  frame_stack: 4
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
  env_kwargs: {}

suspension/QuarterCar-v0:
  n_timesteps: 600000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  frame_stack: 4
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
  env_kwargs: {}

suspension/QuarterCarSemiActive-v0:
  n_timesteps: 600000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  frame_stack: 4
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
  env_kwargs: {}

suspension/FullCar-v0:
  n_timesteps: 600000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  frame_stack: 4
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
  env_kwargs: {}

suspension/FullCarSemiActive-v0:
  n_timesteps: 600000
  policy: MlpPolicy
  n_envs: 8
  normalize: true
  frame_stack: 4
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
  env_kwargs: {}
