algo: ppo
env_id: suspension/QuarterCar-v0
seed: 0
timesteps: 400000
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
  env_kwargs:
    speed_kmh: &id002
    - 20.0
    - 130.0
    road_classes: &id003
    - C
    - D
    - E
    randomize: &id004
      mass: 0.1
      stiffness: 0.1
      damping: 0.1
    reward_weights: &id005
      endstop: 0
      stroke: 0.1
    comfort_weighting: Wk
    observation: sensors
    action_mode: force
  cost_limit: 0.45
  residual: &id001
    controller: passive
    scale: 0.5
  lagrangian: &id006
    ki: 5.0
    lambda_init: 100.0
overrides:
  residual: *id001
  env_kwargs:
    speed_kmh: *id002
    road_classes: *id003
    randomize: *id004
    reward_weights: *id005
    comfort_weighting: Wk
  cost_limit: 0.45
  lagrangian: *id006
selection_suite: validation
selected_at_timestep: 400000
package_version: 0.1.0
command: 'suspension-bench train ppo suspension/QuarterCar-v0 --timesteps 400000 --seed
  0 --n-envs 8 --evaluations 10 --selection-suite validation --torch-threads 1 --params
  ''residual:{controller: passive, scale: 0.5}'' ''env_kwargs:{speed_kmh: [20.0, 130.0],
  road_classes: [C, D, E], randomize: {mass: 0.1, stiffness: 0.1, damping: 0.1}, reward_weights:
  {endstop: 0, stroke: 0.1}, comfort_weighting: Wk}'' --cost-limit 0.45 --lagrangian
  ki:5.0 lambda_init:100.0'
python: 3.11.7
constraint:
  cost_limit: 0.45
  kp: 1.0
  ki: 5.0
  kd: 0.0
  lambda_init: 100.0
  lambda_max: 1000.0
  method: 'PID-Lagrangian (Stooke, Achiam & Abbeel, ICML 2020): reward (r - lambda*cost)
    / (1 + lambda) on the env''s raw reward, before VecNormalize; lambda updated from
    the mean episode sum of info[''cost''] of the episodes finished since its last
    update'
