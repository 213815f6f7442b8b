algo: maddpg
env: mpe2 simple_spread_v3 (N=3)
experiment: simple_spread
n_timesteps: 1500000
resumed_from: null
seed: 0
torch_threads: 1
wall_time_s: 1399.1
