# What `make bench` measures: per env, its step beside its raw scene cost and a peer,
# and the training throughput of these configs (`ceiling`: also on a zero-cost env
# with the same spaces, the most SB3 could do).
- env: multi_robot_navigation_v0
  env_kwargs: {map_name: fig6_1}
  peer: mpe2 simple_spread_v3 (N=3)
  train:
    - {algo: ppo, exp: nav_circle3_fig6_1, ceiling: true}
- env: swarmzoo/ObstacleAvoidance-v0
  env_kwargs: {pairs: fixed}
  peer: gymnasium LunarLanderContinuous-v3
  train:
    - {algo: ddpg, exp: oa_ddpg_fixed}
    - {algo: td3, exp: oa_td3_fixed}
