batch_size: 256
buffer_size: 300000
env: swarmzoo/ObstacleAvoidance-v0
env_kwargs:
  pairs: fixed
gamma: 0.99
gradient_steps: 2
learning_rate: 0.001
learning_starts: 5000
n_envs: 4
n_timesteps: 200000
noise_std: 0.2
noise_type: normal
policy: MlpPolicy
policy_kwargs: dict(net_arch=[200, 100])
tau: 0.005
train_freq: 1
