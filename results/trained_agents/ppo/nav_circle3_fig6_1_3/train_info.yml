algo: ppo
cpu: x86_64
experiment: nav_circle3_fig6_1
n_timesteps: 9830400
resumed_from: results/trained_agents/ppo/nav_circle3_fig6_1_2/nav_circle3_fig6_1.zip
seed: 0
torch_threads: 1
wall_time_s: 795.1
