batch_size: 256
clip_range: 0.2
ent_coef: 0.01
env: collective_transport_v0
env_kwargs:
  layout: nonconvex
gae_lambda: 0.95
gamma: 0.995
learning_rate: 0.0003
n_envs: 4
n_epochs: 10
n_steps: 512
n_timesteps: 500000
policy: MlpPolicy
policy_kwargs: dict(net_arch=[64, 128])
