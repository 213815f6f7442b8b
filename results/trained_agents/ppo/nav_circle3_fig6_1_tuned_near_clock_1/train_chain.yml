logs/ppo/nav_circle3_fig6_1_tuned_near_clock_1/nav_circle3_fig6_1_tuned_near_clock.zip:
  algo: ppo
  completed: false
  cpu: x86_64
  env: multi_robot_navigation_v0
  experiment: nav_circle3_fig6_1_tuned_near_clock
  n_timesteps: 637500
  resumed_from: null
  seed: 0
  stopped_by: the wall-clock limit of 7000 s
  torch_threads: 1
  wall_time_s: 7196.1
logs/ppo/nav_circle3_fig6_1_tuned_near_clock_2/nav_circle3_fig6_1_tuned_near_clock.zip:
  algo: ppo
  completed: false
  cpu: x86_64
  env: multi_robot_navigation_v0
  experiment: nav_circle3_fig6_1_tuned_near_clock
  n_timesteps: 7296120
  resumed_from: logs/ppo/nav_circle3_fig6_1_tuned_near_clock_1/nav_circle3_fig6_1_tuned_near_clock.zip
  seed: 0
  stopped_by: the wall-clock limit of 6300 s
  torch_threads: 1
  wall_time_s: 6306.7
