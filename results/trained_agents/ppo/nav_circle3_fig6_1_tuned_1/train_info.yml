algo: ppo
cpu: x86_64
experiment: nav_circle3_fig6_1_tuned
n_timesteps: 3002880
resumed_from: null
seed: 0
torch_threads: 1
wall_time_s: 878.5
