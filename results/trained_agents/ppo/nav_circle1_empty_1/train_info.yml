algo: ppo
cpu: x86_64
experiment: nav_circle1_empty
n_timesteps: 302080
resumed_from: null
seed: 0
torch_threads: 1
wall_time_s: 304.4
