batch_size: 960
clip_range: 0.2
ent_coef: 0.01
env: multi_robot_navigation_v0
env_kwargs:
  c_agent: 0.1049321626862791
  c_world: 0.22766130660474146
  distance_reward: progress
  l_neg: 0.2
  map_name: fig6_1
  observe_time: true
  r_dir_max: 0.23578241082845536
  r_dist_max: 0.2773764343841548
  r_goal: 2.064647181332226
  timeout: terminate
gae_lambda: 0.95
gamma: 0.99
learning_rate: 0.0003
n_envs: 20
n_epochs: 10
n_steps: 128
n_timesteps: 9830400
policy: MlpPolicy
policy_kwargs: dict(features_extractor_class=LaserCNN, net_arch=[], share_features_extractor=True)
vf_coef: 0.5
