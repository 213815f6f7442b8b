env: idrl_navigation_v0
env_kwargs:
  n_robots: 5
  n_targets: 5
  obstacle_size: 1-2
n_timesteps: 1
policy: none
