algo: ppo
cpu: x86_64
experiment: nav_car2_random
n_timesteps: 3000320
resumed_from: null
seed: 0
torch_threads: 1
wall_time_s: 2197.8
