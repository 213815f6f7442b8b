algo: ppo
cpu: x86_64
experiment: nav_circle1_empty_printed
n_timesteps: 302080
renamed_from: 'nav_circle1_empty (the experiment was renamed after this run; same
  config: distance_reward per_step, map empty)'
resumed_from: null
seed: 0
torch_threads: 1
wall_time_s: 348.5
