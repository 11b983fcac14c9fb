algo: sac
env_id: suspension/FullCarSemiActive-v0
seed: 1
timesteps: 50000
n_envs: 1
hyperparams:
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
    net_arch:
    - 64
    - 64
    use_sde: false
  env_kwargs: {}
selection_suite: validation
selected_at_timestep: 35000
package_version: 0.1.0
command: suspension-bench train sac suspension/FullCarSemiActive-v0 --timesteps 50000
  --seed 1 --n-envs 1 --evaluations 10 --selection-suite validation
python: 3.11.7
