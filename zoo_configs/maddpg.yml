# MADDPG for seed 000 (experiments/algos/maddpg.py): steering only, no target assignment
# (the slides' "centralized learning and decentralized execution, only learn a steering
# policy"). Actor and critic 64-64, Adam lr 1e-3, gamma 0.99, polyak 0.01, noise 0.1,
# batch 256, 4 env copies; the same budget as IDRL.

maddpg_small: &maddpg
  env: idrl_navigation_v0
  env_kwargs: {obstacle_size: "1-2"}
  n_timesteps: !!float 1.5e6
  policy: MlpPolicy
  n_envs: 4
  n_agents: 3
  learning_rate: !!float 1e-3
  buffer_size: 300000
  learning_starts: 10000
  batch_size: 256
  gamma: 0.99
  tau: 0.01
  train_freq: 1
  gradient_steps: 2
  noise_type: normal
  noise_std: 0.1
  policy_kwargs: "dict(net_arch=[64, 64])"

maddpg_large:
  <<: *maddpg
  env_kwargs: {obstacle_size: "3-4"}
