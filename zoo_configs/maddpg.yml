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

# maddpg_* with one change (issue 16, beyond the slides), as zoo_configs/ddpg.yml
# idrl_ddpg_*_shaped for the flat DDPG: the env's potential-based shaping, Phi minus the
# distance to the nearest unreached target in steps at 1 m/s (no targets are assigned), at the
# learner's gamma; 0.6M agent-steps, the shaped DDPG's budget (0.4x the unshaped rows').
maddpg_small_shaped: &maddpg_shaped
  <<: *maddpg
  env_kwargs: {obstacle_size: "1-2", shaping: 1.0, shaping_gamma: 0.99}
  n_timesteps: !!float 6e5

maddpg_large_shaped:
  <<: *maddpg_shaped
  env_kwargs: {obstacle_size: "3-4", shaping: 1.0, shaping_gamma: 0.99}

# maddpg_*_shaped with one change: each robot given one target at random in advance, as the
# flat DDPG (idrl_ddpg_*_shaped) is, so its shaping follows the robot's own target; without
# an assignment every robot's nearest unreached target can be the same one (a probe: at the
# reset of 500 seeded episodes, two robots or more share their nearest target in 83.8%).
maddpg_small_shaped_assigned: &maddpg_shaped_assigned
  <<: *maddpg_shaped
  env_kwargs: {obstacle_size: "1-2", target_assignment: random, shaping: 1.0, shaping_gamma: 0.99}

maddpg_large_shaped_assigned:
  <<: *maddpg_shaped_assigned
  env_kwargs: {obstacle_size: "3-4", target_assignment: random, shaping: 1.0, shaping_gamma: 0.99}
