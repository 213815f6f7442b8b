algo: ppo
cpu: x86_64
experiment: nav_circle3_fig6_1
n_timesteps: 6005760
resumed_from: results/trained_agents/ppo/nav_circle3_fig6_1_1/nav_circle3_fig6_1.zip
seed: 0
torch_threads: 1
wall_time_s: 864.4
