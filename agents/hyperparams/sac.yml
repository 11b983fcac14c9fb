# SAC hyperparameters, rl-baselines3-zoo format, keyed by env id. One setting for every env,
# not tuned per env (see ppo.yml). 50k timesteps: SAC's one gradient step per env step runs at
# ~150 steps/s on this 2-core CPU.

suspension/TractorCabin-v0:
  n_timesteps: 50000
  policy: MlpPolicy
  n_envs: 1
  normalize: true
  frame_stack: 4
  learning_starts: 1000
  buffer_size: 100000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 1
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs: {}

suspension/Macpherson-v0:
  n_timesteps: 50000
  policy: MlpPolicy
  n_envs: 1
  normalize: true
  frame_stack: 4
  learning_starts: 1000
  buffer_size: 100000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 1
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs: {}

suspension/QuarterCar-v0:
  n_timesteps: 50000
  policy: MlpPolicy
  n_envs: 1
  normalize: true
  frame_stack: 4
  learning_starts: 1000
  buffer_size: 100000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 1
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs: {}

suspension/QuarterCarSemiActive-v0:
  n_timesteps: 50000
  policy: MlpPolicy
  n_envs: 1
  normalize: true
  frame_stack: 4
  learning_starts: 1000
  buffer_size: 100000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 1
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs: {}

suspension/FullCar-v0:
  n_timesteps: 50000
  policy: MlpPolicy
  n_envs: 1
  normalize: true
  frame_stack: 4
  learning_starts: 1000
  buffer_size: 100000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 1
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs: {}

suspension/FullCarSemiActive-v0:
  n_timesteps: 50000
  policy: MlpPolicy
  n_envs: 1
  normalize: true
  frame_stack: 4
  learning_starts: 1000
  buffer_size: 100000
  batch_size: 256
  gamma: 0.98
  tau: 0.005
  learning_rate: 0.0003
  train_freq: 1
  gradient_steps: 1
  policy_kwargs:
    net_arch: [64, 64]
  env_kwargs: {}
