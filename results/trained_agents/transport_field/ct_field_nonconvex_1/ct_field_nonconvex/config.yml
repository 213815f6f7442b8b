env: collective_transport_v0
env_kwargs:
  layout: nonconvex
influence: 0.6
k_rep: 1.5
n_timesteps: 1
policy: none
