batch_size: 256
clip_range: 0.2
ent_coef: 0.0
env: idrl_navigation_v0
env_kwargs:
  obstacle_size: 1-2
  target_assignment: random
gae_lambda: 0.95
gamma: 0.99
learning_rate: 0.0003
n_envs: 8
n_epochs: 10
n_steps: 256
n_timesteps: 1500000
policy: MlpPolicy
policy_kwargs: dict(net_arch=dict(pi=[64, 64], vf=[64, 64]), log_std_init=-0.5)
