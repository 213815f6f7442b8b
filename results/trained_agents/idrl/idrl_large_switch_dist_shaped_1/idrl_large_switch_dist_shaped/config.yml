batch_size: 256
buffer_size: 300000
env: idrl_navigation_v0
env_kwargs:
  obstacle_size: 3-4
  shaping: 1.0
  shaping_gamma: 0.99
  switch_cost: 1.0
exploration_final_eps: 0.05
exploration_fraction: 0.3
exploration_initial_eps: 1.0
gamma: 0.99
gradient_steps: 2
learning_rate: 0.001
learning_starts: 10000
n_envs: 4
n_timesteps: 1500000
noise_std: 0.2
noise_type: normal
policy: IDRLPolicy
policy_kwargs: dict(n_targets=3, n_beams=7, switch_distance=0.4, ts_features='distances',
  n_robots=3, distance_gain=4.24)
tau: 0.005
train_freq: 1
