# Scripted frontier-greedy coverage for seed 003 (no learning; experiments/algos/scripted.py).
# `make train` saves it as an agent, so the table treats it like any other row.

cov_frontier:
  env: swarm_coverage_v0
  env_kwargs: {map_name: fig4, view: absolute}
  n_timesteps: 1
  policy: none
