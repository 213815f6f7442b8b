batch_size: 256
clip_range: 0.2
ent_coef: 0.0
env: swarmzoo/ObstacleAvoidance-v0
env_kwargs:
  pairs: random
gae_lambda: 0.95
gamma: 0.99
learning_rate: 0.0003
n_envs: 8
n_epochs: 10
n_steps: 512
n_timesteps: 1000000
policy: MlpPolicy
policy_kwargs: dict(net_arch=dict(pi=[200, 100], vf=[200, 100]), log_std_init=-0.5)
