env: swarm_coverage_v0
env_kwargs:
  map_name: fig4
n_timesteps: 1
policy: none
