batch_size: 640
clip_range: 0.2
ent_coef: 0.01
env: multi_robot_navigation_v0
env_kwargs:
  c_agent: 10.0
  distance_reward: progress
  map_name: car2_random
  observe_index: true
gae_lambda: 0.95
gamma: 0.99
learning_rate: 0.0003
n_envs: 20
n_epochs: 10
n_steps: 128
n_timesteps: 3000000
policy: MlpPolicy
policy_kwargs: dict(features_extractor_class=LaserCNN, net_arch=[], share_features_extractor=True)
vf_coef: 0.5
