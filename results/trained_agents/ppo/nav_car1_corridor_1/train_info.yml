algo: ppo
cpu: x86_64
experiment: nav_car1_corridor
n_timesteps: 601600
resumed_from: null
seed: 0
torch_threads: 1
wall_time_s: 684.8
