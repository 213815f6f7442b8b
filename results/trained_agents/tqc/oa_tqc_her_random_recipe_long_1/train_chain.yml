logs/tqc/oa_tqc_her_random_recipe_long_1/oa_tqc_her_random_recipe_long.zip:
  algo: tqc
  completed: false
  cpu: x86_64
  env: swarmzoo/ObstacleAvoidanceGoal-v0
  experiment: oa_tqc_her_random_recipe_long
  n_timesteps: 247296
  resumed_from: null
  seed: 0
  stopped_by: the wall-clock limit of 1700 s
  torch_threads: 1
  wall_time_s: 1700.9
logs/tqc/oa_tqc_her_random_recipe_long_2/oa_tqc_her_random_recipe_long.zip:
  algo: tqc
  completed: false
  cpu: x86_64
  env: swarmzoo/ObstacleAvoidanceGoal-v0
  experiment: oa_tqc_her_random_recipe_long
  n_timesteps: 457788
  resumed_from: logs/tqc/oa_tqc_her_random_recipe_long_1/oa_tqc_her_random_recipe_long.zip
  seed: 0
  stopped_by: the wall-clock limit of 2000 s
  torch_threads: 1
  wall_time_s: 2000.9
