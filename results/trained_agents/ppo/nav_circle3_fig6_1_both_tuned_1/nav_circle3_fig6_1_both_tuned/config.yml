batch_size: 960
clip_range: 0.2
ent_coef: 0.00014762577588456422
env: multi_robot_navigation_v0
env_kwargs:
  c_agent: 9.566659284558275
  c_world: 3.52028312426562
  distance_reward: progress
  l_neg: 1.9440704481441013
  map_name: fig6_1
  r_dir_max: 0.21127139124859046
  r_dist_max: 1.3699120323459988
  r_goal: 0.9999421503049913
gae_lambda: 0.8
gamma: 0.9
learning_rate: 0.0009614427650681699
max_grad_norm: 1
n_envs: 20
n_epochs: 10
n_steps: 128
n_timesteps: 3000000
policy: MlpPolicy
policy_kwargs: dict(features_extractor_class=LaserCNN, net_arch=[], share_features_extractor=True)
vf_coef: 0.5
