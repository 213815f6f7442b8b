# sb3-contrib's MaskablePPO (the RL Zoo's ppo_mask) for seed 003, beyond the paper (issue
# 17): the robots choose only among moves that stay on the grid and out of obstacles
# (envs/swarm_coverage.py, action_masks), so the refused moves that stall the absolute-view
# agent on unseen maps (make coverage-diagnosis) cannot be chosen. The paper's PPO settings
# of zoo_configs/ppo.yml's cov_fig4, with the egocentric 25 x 25 view and EgoGridCNN (see
# cov_fig4_ego there).

cov_fig4_ego: &coverage_mask      # the paper's recipe: one map, 1500 episodes
  env: swarm_coverage_v0
  env_kwargs: {map_name: fig4, view: egocentric, view_size: 25}
  n_timesteps: !!float 2.25e6
  policy: MlpPolicy
  n_envs: 8
  n_steps: 128
  batch_size: 64
  n_epochs: 4
  learning_rate: !!float 3e-4
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.01
  policy_kwargs: "dict(features_extractor_class=EgoGridCNN, net_arch=[])"

cov_random_ego:                   # a new random map every episode, a longer budget
  <<: *coverage_mask
  env_kwargs: {map_name: random, view: egocentric, view_size: 25}
  n_timesteps: !!float 6e6
