batch_size: 64
clip_range: 0.2
ent_coef: 0.01
env: swarm_coverage_v0
env_kwargs:
  map_name: random
  view: egocentric
  view_size: 25
gae_lambda: 0.95
gamma: 0.99
learning_rate: 0.0003
n_envs: 8
n_epochs: 4
n_steps: 128
n_timesteps: 6000000
policy: MlpPolicy
policy_kwargs: dict(features_extractor_class=EgoGridCNN, net_arch=[])
