algo: sac
env_id: suspension/FullCar-v0
seed: 0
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
  env_kwargs:
    speed_kmh:
    - 20.0
    - 130.0
    road_classes:
    - A
    - B
    - C
    - D
    - E
    randomize:
      mass: 0.1
      stiffness: 0.1
      damping: 0.1
    reward_weights:
      endstop: 0
  cost_limit: 0.1
overrides: {}
selection_suite: validation
selected_at_timestep: 120000
package_version: 0.1.0
command: suspension-bench train sac suspension/FullCar-v0 --timesteps 150000 --seed
  0 --n-envs 8 --evaluations 10 --selection-suite validation --torch-threads 1
python: 3.11.7
constraint:
  cost_limit: 0.1
  kp: 1.0
  ki: 1.0
  kd: 0.0
  lambda_init: 0.0
  lambda_max: 1000.0
  method: 'PID-Lagrangian (Stooke, Achiam & Abbeel, ICML 2020): reward (r - lambda*cost)
    / (1 + lambda) on the env''s raw reward, before VecNormalize; lambda updated from
    the mean episode sum of info[''cost''] of the episodes finished since its last
    update'
