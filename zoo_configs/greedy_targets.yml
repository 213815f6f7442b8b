# Scripted nearest-free-target baseline for seed 000 (no learning; experiments/algos/scripted.py).

greedy_small: &greedy
  env: idrl_navigation_v0
  env_kwargs: {obstacle_size: "1-2"}
  n_timesteps: 1
  policy: none

greedy_large:
  <<: *greedy
  env_kwargs: {obstacle_size: "3-4"}

greedy_small_5:                   # beside IDRL's future-work row: 5 robots, 5 targets
  <<: *greedy
  env_kwargs: {obstacle_size: "1-2", n_robots: 5, n_targets: 5}
