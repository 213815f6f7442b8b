env: swarmzoo/ObstacleAvoidance-v0
env_kwargs:
  pairs: random
influence: 0.8
k_rep: 0.25
k_turn: 4.0
n_timesteps: 1
policy: none
slow_down: 0.5
swirl: 0.6
