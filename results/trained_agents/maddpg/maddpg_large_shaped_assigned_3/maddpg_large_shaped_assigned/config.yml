batch_size: 256
buffer_size: 300000
env: idrl_navigation_v0
env_kwargs:
  obstacle_size: 3-4
  shaping: 1.0
  shaping_gamma: 0.99
  target_assignment: random
gamma: 0.99
gradient_steps: 2
learning_rate: 0.001
learning_starts: 10000
n_agents: 3
n_envs: 4
n_timesteps: 600000
noise_std: 0.1
noise_type: normal
policy: MlpPolicy
policy_kwargs: dict(net_arch=[64, 64])
tau: 0.01
train_freq: 1
