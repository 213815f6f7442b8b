env: idrl_navigation_v0
env_kwargs:
  obstacle_size: 3-4
n_timesteps: 1
policy: none
