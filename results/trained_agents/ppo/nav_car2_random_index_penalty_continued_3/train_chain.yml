logs/ppo/nav_car2_random_index_penalty_5/nav_car2_random_index_penalty.zip:
  algo: ppo
  completed: true
  cpu: x86_64
  env: multi_robot_navigation_v0
  experiment: nav_car2_random_index_penalty
  n_timesteps: 6000640
  resumed_from: null
  seed: 2
  torch_threads: 1
  wall_time_s: 3044.7
