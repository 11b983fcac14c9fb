algo: ppo
env_id: suspension/TractorCabin-v0
seed: 2
timesteps: 200000
n_envs: 8
hyperparams:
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
    net_arch:
    - 64
    - 64
    log_std_init: -1.0
  env_kwargs:
    speed_kmh:
    - 2.0
    - 18.0
    road_classes:
    - A
    - B
    - C
    - D
    - E
    - F
    randomize:
      mass: 0.1
      stiffness: 0.1
      damping: 0.1
    reward_weights:
      endstop: 0
    observation: sensors
    action_mode: damping
  cost_limit: 0.5
  residual: &id001
    controller: lqg
    scale: 0.5
  shield: &id002
    horizon_s: 0.01
    margin: 0.8
overrides:
  residual: *id001
  shield: *id002
  cost_limit: 0.5
selection_suite: validation
selected_at_timestep: 200704
package_version: 0.1.0
command: 'suspension-bench train ppo suspension/TractorCabin-v0 --timesteps 200000
  --seed 2 --n-envs 8 --evaluations 10 --selection-suite validation --torch-threads
  1 --params ''residual:{controller: lqg, scale: 0.5}'' ''shield:{horizon_s: 0.01,
  margin: 0.8}'' --cost-limit 0.5'
python: 3.11.7
constraint:
  cost_limit: 0.5
  kp: 1.0
  ki: 1.0
  kd: 0.0
  lambda_init: 0.0
  lambda_max: 1000.0
  method: 'PID-Lagrangian (Stooke, Achiam & Abbeel, ICML 2020): reward (r - lambda*cost)
    / (1 + lambda) on the env''s raw reward, before VecNormalize; lambda updated from
    the mean episode sum of info[''cost''] of the episodes finished since its last
    update'
