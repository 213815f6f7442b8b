batch_size: 640
clip_range: 0.2
ent_coef: 0.01
env: multi_robot_navigation_v0
env_kwargs:
  c_agent: 10.0
  c_world: 3.0
  distance_reward: progress
  map_name: car2_random
gae_lambda: 0.95
gamma: 0.99
learning_rate: 0.0003
n_envs: 20
n_epochs: 4
n_steps: 128
n_timesteps: 2000000
policy: SequenceLstmPolicy
policy_kwargs: dict(features_extractor_class=LaserCNN, net_arch=[], lstm_hidden_size=128)
vf_coef: 0.5
