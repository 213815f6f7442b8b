table: seed004_obstacle_avoidance
title: 'Seed 004: one P3-DX robot avoiding obstacles on its way to a goal'
source: 'seed 004, Results: ''a success rate exceeding 50%'' for DDPG over 100 evaluation episodes (Figs.
  8-9); no other figure is published'
metrics:
- success
- collision
- timeout
- time_to_goal
- time_to_collision
- reach_at_collision
- progress_at_collision
- progress_at_timeout
- success@100
n_episodes: 500
curves:
- y: success
  name: success_dense
  window: 100
  title: 'Seed 004 Fig. 9: success rate during training, the paper''s dense reward (rolling 100 episodes)'
  rows:
  - oa_ddpg_fixed
rows:
- row: DDPG, the 15 fixed pairs
  experiment: oa_ddpg_fixed
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_1/oa_ddpg_fixed.zip
  paper:
    success@100: '> 0.5'
- row: 'DDPG, the 15 fixed pairs: training seed 1'
  experiment: oa_ddpg_fixed
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_2/oa_ddpg_fixed.zip
  trajectories: 0
- row: 'DDPG, the 15 fixed pairs: training seed 2'
  experiment: oa_ddpg_fixed
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_3/oa_ddpg_fixed.zip
  trajectories: 0
- row: 'DDPG, the 15 fixed pairs: 3 training seeds'
  experiment: oa_ddpg_fixed
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_1/oa_ddpg_fixed.zip
  pool:
  - DDPG, the 15 fixed pairs
  - 'DDPG, the 15 fixed pairs: training seed 1'
  - 'DDPG, the 15 fixed pairs: training seed 2'
  paper:
    success@100: '> 0.5'
claims:
- claim: 'DDPG succeeds in more than half of its episodes (the seed''s Results; ours with the r_goal 1 of oa_ddpg_fixed, one training seed)'
  metric: success
  a: DDPG, the 15 fixed pairs
  holds_if: a >= 0.5
notes: 'Success@100 is success over the first 100 test episodes, as the seed counts it (its Figs. 8-9:
  above 50% for DDPG). Every row trains DDPG for 2e5 steps on the 15 fixed pairs, with seed 0 unless its
  name gives a training seed. Test episodes: 500 a row (the issue asked for 1000), for make reproduce-table''s
  15-minute budget; success@100, the seed''s count, is the first 100 of them.

  DDPG (oa_ddpg_fixed) on the fixed pairs from 3 training seeds: oa_ddpg_fixed from seeds 1 and 2 (1928
  and 3097 s on loaded cores) succeeds in 25.4% and 5.2%, beside seed 0''s 44.2%, so 24.9% pooled: seed
  0 was the lucky one, and plain DDPG does not meet the seed''s 50% over seeds. Its failures are timeouts
  that park next to the goal (progress_at_timeout in seed004_obstacle_avoidance_beyond).

  The rows beyond the paper (TD3, PPO, the potential field, random pairs, DDPG with r_goal 100, two rates
  or 5x the budget, and the HER rows of issue 18) and their claims are in seed004_obstacle_avoidance_beyond
  (make reproduce-beyond).'
