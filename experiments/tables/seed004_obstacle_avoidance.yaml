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
- success@100
n_episodes: 500
curves:
- y: success
  window: 100
  title: 'Seed 004 Fig. 9: success rate during training (rolling 100 episodes)'
rows:
- row: DDPG, the 15 fixed pairs
  experiment: oa_ddpg_fixed
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_1/oa_ddpg_fixed.zip
  paper:
    success@100: '> 0.5'
- row: TD3, the 15 fixed pairs
  experiment: oa_td3_fixed
  algo: td3
  agent: results/trained_agents/td3/oa_td3_fixed_1/oa_td3_fixed.zip
- row: DDPG + HER (goal variant), the 15 fixed pairs
  experiment: oa_ddpg_her_fixed
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_her_fixed_1/oa_ddpg_her_fixed.zip
- row: TD3 + HER (goal variant), the 15 fixed pairs
  experiment: oa_td3_her_fixed
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_fixed_1/oa_td3_her_fixed.zip
- row: PPO (continuous), the 15 fixed pairs
  experiment: oa_ppo_fixed
  algo: ppo
  agent: results/trained_agents/ppo/oa_ppo_fixed_1/oa_ppo_fixed.zip
- row: potential field (scripted, no learning), the 15 fixed pairs
  experiment: oa_pf_fixed
  algo: potential_field
  agent: results/trained_agents/potential_field/oa_pf_fixed_1/oa_pf_fixed.zip
- row: DDPG, random pairs
  experiment: oa_ddpg_random
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_random_1/oa_ddpg_random.zip
- row: TD3, random pairs
  experiment: oa_td3_random
  algo: td3
  agent: results/trained_agents/td3/oa_td3_random_1/oa_td3_random.zip
- row: DDPG + HER (goal variant), random pairs
  experiment: oa_ddpg_her_random
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_her_random_1/oa_ddpg_her_random.zip
- row: TD3 + HER (goal variant), random pairs
  experiment: oa_td3_her_random
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_1/oa_td3_her_random.zip
- row: PPO (continuous), random pairs
  experiment: oa_ppo_random
  algo: ppo
  agent: results/trained_agents/ppo/oa_ppo_random_1/oa_ppo_random.zip
- row: potential field (scripted, no learning), random pairs
  experiment: oa_pf_random
  algo: potential_field
  agent: results/trained_agents/potential_field/oa_pf_random_1/oa_pf_random.zip
- row: 'beyond: DDPG with learning rate 1e-4 (DDPG''s paper) and 3e5 steps, the 15 fixed pairs'
  experiment: oa_ddpg_fixed_slow
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_slow_1/oa_ddpg_fixed_slow.zip
- row: 'beyond: DDPG with r_goal 100 (arriving worth about what the approach pays), the 15 fixed pairs'
  experiment: oa_ddpg_fixed_goal100
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_goal100_1/oa_ddpg_fixed_goal100.zip
  paper:
    success@100: '> 0.5'
- row: 'beyond: DDPG with r_goal 100 (arriving worth about what the approach pays), the 15 fixed pairs: training seed 1'
  experiment: oa_ddpg_fixed_goal100
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_goal100_2/oa_ddpg_fixed_goal100.zip
  trajectories: 0
- row: 'beyond: DDPG with r_goal 100 (arriving worth about what the approach pays), the 15 fixed pairs: training seed 2'
  experiment: oa_ddpg_fixed_goal100
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_goal100_3/oa_ddpg_fixed_goal100.zip
  trajectories: 0
- row: 'beyond: DDPG with r_goal 100 (arriving worth about what the approach pays), the 15 fixed pairs: 3 training seeds'
  experiment: oa_ddpg_fixed_goal100
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_goal100_1/oa_ddpg_fixed_goal100.zip
  pool:
  - 'beyond: DDPG with r_goal 100 (arriving worth about what the approach pays), the 15 fixed pairs'
  - 'beyond: DDPG with r_goal 100 (arriving worth about what the approach pays), the 15 fixed pairs: training seed 1'
  - 'beyond: DDPG with r_goal 100 (arriving worth about what the approach pays), the 15 fixed pairs: training seed 2'
  paper:
    success@100: '> 0.5'
claims:
- claim: 'DDPG succeeds in more than half of its episodes (the seed''s Results, Figs. 8-9; ours with r_goal 100, 3 training seeds)'
  metric: success
  a: 'beyond: DDPG with r_goal 100 (arriving worth about what the approach pays), the 15 fixed pairs: 3 training seeds'
  holds_if: a >= 0.5
- claim: 'DDPG succeeds in more than half of its episodes (the seed''s Results; ours with the r_goal 1 of oa_ddpg_fixed, one training seed)'
  metric: success
  a: DDPG, the 15 fixed pairs
  holds_if: a >= 0.5
notes: 'Success@100 is success over the first 100 test episodes, as the seed counts it (its Figs. 8-9:
  above 50% for DDPG). Every learning row trains 2e5 steps (PPO 1e6) with seed 0; the goal variant (HER
  rows) pays the sparse reward 0 at the goal and -1 a step, and a collision costs 50 and ends the episode.
  The scripted potential field steers from the same 16 sonars and the goal''s bearing. oa_ddpg_fixed_slow
  (beyond) is DDPG with the learning rate of its own paper (1e-4) and 3e5 steps; oa_ddpg_fixed_goal100
  (beyond, issue 18) is oa_ddpg_fixed with one change, r_goal 100 instead of 1 (eq. 8 leaves r_goal to
  us; at 1 arriving is a hundredth of what the approach pays, and oa_ddpg_fixed''s timeouts park next to
  the goal): training seeds 0, 1, 2 in 1824, 2399 and 2389 s on loaded cores (training success 0.71-0.93 from 30k steps on for seed 0). Test episodes: 500 a
  row (the issue asked for 1000): make reproduce-table already runs over its 15-minute budget at 500;
  success@100, the seed''s count, is the first 100 of them. How far an episode got when a collision
  ended it (issue 18): time_to_collision, reach_at_collision (the straight-line distance from the start)
  and progress_at_collision (the share of the start''s distance to the goal closed; negative: further
  away than the start), over the episodes a collision ended. The HER rows'' relabelled goals are the
  positions their episodes reached, so reach_at_collision bounds how far from the start a relabelled
  goal lies in an episode that crashes. make her-goals (results/tables/her_goals_*.md, 100 test episodes of
  each shipped DDPG/TD3+HER agent, greedy actions) measures the same for all of their episodes: the
  median episode gets 0.51-1.03 m from its start, where random pairs start at least 2 m from their goal,
  so HER''s future goals teach hops of about a metre; the union of 100 episodes visits 39% of the free
  0.25 m cells on the fixed pairs and 77% on the random ones.'
