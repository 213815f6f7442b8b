batch_size: 256
buffer_size: 1000000
env: collective_transport_v0
env_kwargs:
  goal_cos: true
  layout: baseline
  shaping: 1.0
  shaping_gamma: 0.99997
exploration_final_eps: 0.01
exploration_fraction: 0.15
exploration_initial_eps: 1.0
gamma: 0.995
gradient_steps: 1
learning_rate: 0.0001
learning_starts: 10000
n_envs: 8
n_timesteps: 8000000
policy: MlpPolicy
policy_kwargs: dict(net_arch=[64, 128], n_quantiles=25, optimizer_class=th.optim.RMSprop)
target_update_interval: 32000
train_freq: 1
