results/trained_agents/ppo/nav_car2_random_1/nav_car2_random.zip:
  algo: ppo
  cpu: x86_64
  experiment: nav_car2_random
  n_timesteps: 3000320
  resumed_from: null
  seed: 0
  torch_threads: 1
  wall_time_s: 2197.8
results/trained_agents/ppo/nav_car2_random_2/nav_car2_random.zip:
  algo: ppo
  cpu: x86_64
  experiment: nav_car2_random
  n_timesteps: 6000640
  resumed_from: results/trained_agents/ppo/nav_car2_random_1/nav_car2_random.zip
  seed: 0
  torch_threads: 1
  wall_time_s: 1148.1
results/trained_agents/ppo/nav_car2_random_penalty_1/nav_car2_random_penalty.zip:
  algo: ppo
  completed: true
  cpu: x86_64
  env: multi_robot_navigation_v0
  experiment: nav_car2_random_penalty
  n_timesteps: 9000960
  resumed_from: results/trained_agents/ppo/nav_car2_random_2/nav_car2_random.zip
  seed: 0
  torch_threads: 1
  wall_time_s: 996.5
results/trained_agents/ppo/nav_car2_random_progress_1/nav_car2_random_progress.zip:
  algo: ppo
  completed: true
  cpu: x86_64
  env: multi_robot_navigation_v0
  experiment: nav_car2_random_progress
  n_timesteps: 12001280
  resumed_from: results/trained_agents/ppo/nav_car2_random_penalty_1/nav_car2_random_penalty.zip
  seed: 0
  torch_threads: 1
  wall_time_s: 885.2
