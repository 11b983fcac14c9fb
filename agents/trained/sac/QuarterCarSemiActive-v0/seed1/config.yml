algo: sac
env_id: suspension/QuarterCarSemiActive-v0
seed: 1
timesteps: 150000
n_envs: 8
hyperparams:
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
    net_arch:
    - 64
    - 64
    use_sde: false
  env_kwargs: {}
selection_suite: validation
selected_at_timestep: 15000
package_version: 0.1.0
command: suspension-bench train sac suspension/QuarterCarSemiActive-v0 --timesteps
  150000 --seed 1 --n-envs 8 --evaluations 10 --selection-suite validation --torch-threads
  1
python: 3.11.7
