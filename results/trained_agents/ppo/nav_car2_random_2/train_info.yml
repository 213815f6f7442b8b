algo: ppo
cpu: x86_64
experiment: nav_car2_random
n_timesteps: 6000640
resumed_from: results/trained_agents/ppo/nav_car2_random_1/nav_car2_random.zip
seed: 0
torch_threads: 1
wall_time_s: 1148.1
