# Scripted potential-field controller for seed 004 (no learning; experiments/algos/scripted.py).
# `make train` saves its settings as an agent, so the table treats it like any other row.

oa_pf_fixed: &oa_pf
  env: swarmzoo/ObstacleAvoidance-v0
  env_kwargs: {pairs: fixed}
  n_timesteps: 1
  policy: none
  k_rep: 0.25
  influence: 0.8
  swirl: 0.6
  k_turn: 4.0
  slow_down: 0.5

oa_pf_random:
  <<: *oa_pf
  env_kwargs: {pairs: random}
