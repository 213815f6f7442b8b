logs/sac/oa_sac_her_random_recipe_long_3/oa_sac_her_random_recipe_long.zip:
  algo: sac
  completed: false
  cpu: x86_64
  env: swarmzoo/ObstacleAvoidanceGoal-v0
  experiment: oa_sac_her_random_recipe_long
  n_timesteps: 264632
  resumed_from: null
  seed: 2
  stopped_by: 'KeyboardInterrupt: SIGTERM'
  torch_threads: 1
  wall_time_s: 4459.4
