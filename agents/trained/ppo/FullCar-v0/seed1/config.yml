algo: ppo
env_id: suspension/FullCar-v0
seed: 1
timesteps: 600000
n_envs: 8
hyperparams:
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
    net_arch:
    - 64
    - 64
    log_std_init: -1.0
  env_kwargs: {}
selection_suite: validation
selected_at_timestep: 180000
package_version: 0.1.0
command: suspension-bench train ppo suspension/FullCar-v0 --timesteps 600000 --seed
  1 --n-envs 8 --evaluations 10 --selection-suite validation --torch-threads 1
python: 3.11.7
