# Seed 001 with the padding of finished robots left out of PPO's update
# (experiments/algos/masked_ppo.py), otherwise the thesis's PPO of zoo_configs/ppo.yml:
# compared at 3M agent-steps with the shipped nav_circle3_fig6_1_1 (same seed, same budget).

nav_circle3_fig6_1_masked:
  env: multi_robot_navigation_v0
  env_kwargs: {map_name: fig6_1, distance_reward: progress}
  n_timesteps: !!float 3e6
  policy: MlpPolicy
  n_envs: 20
  n_steps: 128
  batch_size: 960
  n_epochs: 10
  learning_rate: !!float 3e-4
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  vf_coef: 0.5
  ent_coef: 0.01
  policy_kwargs: "dict(features_extractor_class=LaserCNN, net_arch=[], share_features_extractor=True)"
