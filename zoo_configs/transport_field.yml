# Scripted potential-field transport for seed 002 (no learning; experiments/algos/scripted.py).

ct_field_nonconvex: &ct_field
  env: collective_transport_v0
  env_kwargs: {layout: nonconvex}
  n_timesteps: 1
  policy: none
  k_rep: 1.5
  influence: 0.6

ct_field_obstacles:
  <<: *ct_field
  env_kwargs: {layout: obstacles}
