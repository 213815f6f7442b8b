table: seed004_obstacle_avoidance_beyond
title: 'Seed 004 beyond the paper: TD3, PPO, the potential field, random pairs, DDPG''s tries and HER'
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
  - oa_ddpg_random
  - oa_td3_fixed
  - oa_td3_random
  - oa_ppo_fixed
  - oa_ppo_random
  - oa_ddpg_fixed_slow
  - oa_ddpg_fixed_goal100
  - oa_ddpg_fixed_long
  - oa_ddpg_fixed_two_rates
- y: success
  name: success_her
  window: 100
  title: 'Seed 004, beyond the paper: success rate during training, HER on the sparse goal reward (rolling 100 episodes)'
  rows: [oa_ddpg_her_fixed, oa_ddpg_her_random, oa_td3_her_fixed, oa_td3_her_random,
    oa_td3_her_fixed_stop, oa_td3_her_fixed_terminal, oa_td3_her_random_frame,
    oa_td3_her_random_recipe, oa_td3_her_random_recipe_long, oa_sac_her_random_recipe_long,
    oa_tqc_her_random_recipe_300k, oa_tqc_her_random_recipe_long]
rows:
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
- row: 'beyond: DDPG with its paper''s two rates (the actor 1e-4, the critic 1e-3), the 15 fixed pairs'
  experiment: oa_ddpg_fixed_two_rates
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_two_rates_1/oa_ddpg_fixed_two_rates.zip
  paper:
    success@100: '> 0.5'
- row: 'beyond: DDPG with its paper''s two rates (the actor 1e-4, the critic 1e-3), the 15 fixed pairs: training seed 1'
  experiment: oa_ddpg_fixed_two_rates
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_two_rates_2/oa_ddpg_fixed_two_rates.zip
  trajectories: 0
- row: 'beyond: DDPG with its paper''s two rates (the actor 1e-4, the critic 1e-3), the 15 fixed pairs: training seed 2'
  experiment: oa_ddpg_fixed_two_rates
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_two_rates_3/oa_ddpg_fixed_two_rates.zip
  trajectories: 0
- row: 'beyond: DDPG with its paper''s two rates (the actor 1e-4, the critic 1e-3), the 15 fixed pairs: 3 training seeds'
  experiment: oa_ddpg_fixed_two_rates
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_two_rates_1/oa_ddpg_fixed_two_rates.zip
  pool:
  - 'beyond: DDPG with its paper''s two rates (the actor 1e-4, the critic 1e-3), the 15 fixed pairs'
  - 'beyond: DDPG with its paper''s two rates (the actor 1e-4, the critic 1e-3), the 15 fixed pairs: training seed 1'
  - 'beyond: DDPG with its paper''s two rates (the actor 1e-4, the critic 1e-3), the 15 fixed pairs: training seed 2'
  paper:
    success@100: '> 0.5'
- row: 'beyond: DDPG with 5x the budget (1e6 steps), the 15 fixed pairs'
  experiment: oa_ddpg_fixed_long
  algo: ddpg
  agent: results/trained_agents/ddpg/oa_ddpg_fixed_long_1/oa_ddpg_fixed_long.zip
  trajectories: 0
  paper:
    success@100: '> 0.5'
- row: 'beyond: TD3 + HER (goal variant), random pairs, the goal''s distance and bearing in the robot frame'
  experiment: oa_td3_her_random_frame
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_frame_1/oa_td3_her_random_frame.zip
  trajectories: 0
- row: 'beyond: TD3 + HER (goal variant), random pairs, the goal''s distance and bearing in the robot frame: training seed 1'
  curve_label: 'oa_td3_her_random_frame, seed 1'
  experiment: oa_td3_her_random_frame
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_frame_2/oa_td3_her_random_frame.zip
  trajectories: 0
- row: 'beyond: TD3 + HER (goal variant), random pairs, the goal''s distance and bearing in the robot frame: training seed 2'
  curve_label: 'oa_td3_her_random_frame, seed 2'
  experiment: oa_td3_her_random_frame
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_frame_3/oa_td3_her_random_frame.zip
  trajectories: 0
- row: 'beyond: TD3 + HER (goal variant), random pairs, the goal''s distance and bearing in the robot frame: 3 training seeds'
  experiment: oa_td3_her_random_frame
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_frame_1/oa_td3_her_random_frame.zip
  trajectories: 0
  pool:
  - 'beyond: TD3 + HER (goal variant), random pairs, the goal''s distance and bearing in the robot frame'
  - 'beyond: TD3 + HER (goal variant), random pairs, the goal''s distance and bearing in the robot frame: training seed 1'
  - 'beyond: TD3 + HER (goal variant), random pairs, the goal''s distance and bearing in the robot frame: training seed 2'
- row: 'beyond: the goal-frame TD3 + HER of training seed 0 (trained on random pairs) on the 15 fixed pairs'
  experiment: oa_td3_her_random_frame
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_frame_1/oa_td3_her_random_frame.zip
  env_kwargs: {pairs: fixed}
  trajectories: 0
- row: 'beyond: TD3 + HER (goal variant), the 15 fixed pairs, a collision stopping the robot instead of ending the episode'
  experiment: oa_td3_her_fixed_stop
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_fixed_stop_1/oa_td3_her_fixed_stop.zip
  trajectories: 0
- row: 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together (relabelled ends, the goal in the robot frame, gamma 0.99 with a collision costing 150)'
  experiment: oa_td3_her_random_recipe
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_recipe_1/oa_td3_her_random_recipe.zip
  trajectories: 0
- row: 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together (relabelled ends, the goal in the robot frame, gamma 0.99 with a collision costing 150): training seed 1'
  curve_label: 'oa_td3_her_random_recipe, seed 1'
  experiment: oa_td3_her_random_recipe
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_recipe_2/oa_td3_her_random_recipe.zip
  trajectories: 0
- row: 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together (relabelled ends, the goal in the robot frame, gamma 0.99 with a collision costing 150): training seed 2'
  curve_label: 'oa_td3_her_random_recipe, seed 2'
  experiment: oa_td3_her_random_recipe
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_recipe_3/oa_td3_her_random_recipe.zip
  trajectories: 0
- row: 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together (relabelled ends, the goal in the robot frame, gamma 0.99 with a collision costing 150): 3 training seeds'
  experiment: oa_td3_her_random_recipe
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_recipe_1/oa_td3_her_random_recipe.zip
  trajectories: 0
  pool:
  - 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together (relabelled ends, the goal in the robot frame, gamma 0.99 with a collision costing 150)'
  - 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together (relabelled ends, the goal in the robot frame, gamma 0.99 with a collision costing 150): training seed 1'
  - 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together (relabelled ends, the goal in the robot frame, gamma 0.99 with a collision costing 150): training seed 2'
- row: 'beyond: the three-findings TD3 + HER (trained on random pairs) on the 15 fixed pairs'
  experiment: oa_td3_her_random_recipe
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_recipe_1/oa_td3_her_random_recipe.zip
  env_kwargs: {pairs: fixed}
  trajectories: 0
- row: 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together, 2.5x the budget (5e5 agent-steps)'
  experiment: oa_td3_her_random_recipe_long
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_recipe_long_1/oa_td3_her_random_recipe_long.zip
  trajectories: 0
- row: 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together, 2.5x the budget (5e5 agent-steps): training seed 1'
  curve_label: 'oa_td3_her_random_recipe_long, seed 1'
  experiment: oa_td3_her_random_recipe_long
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_recipe_long_2/oa_td3_her_random_recipe_long.zip
  trajectories: 0
- row: 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together, 2.5x the budget (5e5 agent-steps): training seed 2'
  curve_label: 'oa_td3_her_random_recipe_long, seed 2'
  experiment: oa_td3_her_random_recipe_long
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_recipe_long_3/oa_td3_her_random_recipe_long.zip
  trajectories: 0
- row: 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together, 2.5x the budget (5e5 agent-steps): 3 training seeds'
  experiment: oa_td3_her_random_recipe_long
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_recipe_long_1/oa_td3_her_random_recipe_long.zip
  trajectories: 0
  pool:
  - 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together, 2.5x the budget (5e5 agent-steps)'
  - 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together, 2.5x the budget (5e5 agent-steps): training seed 1'
  - 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together, 2.5x the budget (5e5 agent-steps): training seed 2'
- row: 'beyond: the three-findings TD3 + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs'
  experiment: oa_td3_her_random_recipe_long
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_recipe_long_1/oa_td3_her_random_recipe_long.zip
  env_kwargs: {pairs: fixed}
  trajectories: 0
- row: 'beyond: the three-findings TD3 + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs: training seed 1'
  experiment: oa_td3_her_random_recipe_long
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_recipe_long_2/oa_td3_her_random_recipe_long.zip
  env_kwargs: {pairs: fixed}
  trajectories: 0
- row: 'beyond: the three-findings TD3 + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs: training seed 2'
  experiment: oa_td3_her_random_recipe_long
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_recipe_long_3/oa_td3_her_random_recipe_long.zip
  env_kwargs: {pairs: fixed}
  trajectories: 0
- row: 'beyond: the three-findings TD3 + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs: 3 training seeds'
  experiment: oa_td3_her_random_recipe_long
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_random_recipe_long_1/oa_td3_her_random_recipe_long.zip
  env_kwargs: {pairs: fixed}
  trajectories: 0
  pool:
  - 'beyond: the three-findings TD3 + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs'
  - 'beyond: the three-findings TD3 + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs: training seed 1'
  - 'beyond: the three-findings TD3 + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs: training seed 2'
- row: 'beyond: SAC + HER (goal variant), random pairs, issue 18''s three findings together (the TD3 recipe''s, 5e5 agent-steps)'
  experiment: oa_sac_her_random_recipe_long
  algo: sac
  agent: results/trained_agents/sac/oa_sac_her_random_recipe_long_1/oa_sac_her_random_recipe_long.zip
  trajectories: 0
- row: 'beyond: the three-findings SAC + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs'
  experiment: oa_sac_her_random_recipe_long
  algo: sac
  agent: results/trained_agents/sac/oa_sac_her_random_recipe_long_1/oa_sac_her_random_recipe_long.zip
  env_kwargs: {pairs: fixed}
  trajectories: 0
- row: 'beyond: SAC + HER (goal variant), random pairs, issue 18''s three findings together (the TD3 recipe''s, 5e5 agent-steps): training seed 1'
  experiment: oa_sac_her_random_recipe_long
  algo: sac
  agent: results/trained_agents/sac/oa_sac_her_random_recipe_long_2/oa_sac_her_random_recipe_long.zip
  trajectories: 0
- row: 'beyond: the three-findings SAC + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs: training seed 1'
  experiment: oa_sac_her_random_recipe_long
  algo: sac
  agent: results/trained_agents/sac/oa_sac_her_random_recipe_long_2/oa_sac_her_random_recipe_long.zip
  env_kwargs: {pairs: fixed}
  trajectories: 0
- row: 'beyond: SAC + HER (goal variant), random pairs, issue 18''s three findings together (the TD3 recipe''s, 5e5 agent-steps): training seed 2'
  experiment: oa_sac_her_random_recipe_long
  algo: sac
  agent: results/trained_agents/sac/oa_sac_her_random_recipe_long_3/oa_sac_her_random_recipe_long.zip
  trajectories: 0
- row: 'beyond: the three-findings SAC + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs: training seed 2'
  experiment: oa_sac_her_random_recipe_long
  algo: sac
  agent: results/trained_agents/sac/oa_sac_her_random_recipe_long_3/oa_sac_her_random_recipe_long.zip
  env_kwargs: {pairs: fixed}
  trajectories: 0
- row: 'beyond: SAC + HER (goal variant), random pairs, issue 18''s three findings together (the TD3 recipe''s, 5e5 agent-steps): 3 training seeds'
  experiment: oa_sac_her_random_recipe_long
  algo: sac
  agent: results/trained_agents/sac/oa_sac_her_random_recipe_long_1/oa_sac_her_random_recipe_long.zip
  pool:
  - 'beyond: SAC + HER (goal variant), random pairs, issue 18''s three findings together (the TD3 recipe''s, 5e5 agent-steps)'
  - 'beyond: SAC + HER (goal variant), random pairs, issue 18''s three findings together (the TD3 recipe''s, 5e5 agent-steps): training seed 1'
  - 'beyond: SAC + HER (goal variant), random pairs, issue 18''s three findings together (the TD3 recipe''s, 5e5 agent-steps): training seed 2'
- row: 'beyond: the three-findings SAC + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs: 3 training seeds'
  experiment: oa_sac_her_random_recipe_long
  algo: sac
  agent: results/trained_agents/sac/oa_sac_her_random_recipe_long_1/oa_sac_her_random_recipe_long.zip
  env_kwargs: {pairs: fixed}
  pool:
  - 'beyond: the three-findings SAC + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs'
  - 'beyond: the three-findings SAC + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs: training seed 1'
  - 'beyond: the three-findings SAC + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs: training seed 2'
- row: 'beyond: TQC + HER (goal variant), random pairs, issue 18''s three findings together (3e5 agent-steps, one gradient step per 4)'
  experiment: oa_tqc_her_random_recipe_300k
  algo: tqc
  agent: results/trained_agents/tqc/oa_tqc_her_random_recipe_300k_1/oa_tqc_her_random_recipe_300k.zip
  trajectories: 0
- row: 'beyond: the three-findings TQC + HER at 3e5 agent-steps (trained on random pairs) on the 15 fixed pairs'
  experiment: oa_tqc_her_random_recipe_300k
  algo: tqc
  agent: results/trained_agents/tqc/oa_tqc_her_random_recipe_300k_1/oa_tqc_her_random_recipe_300k.zip
  env_kwargs: {pairs: fixed}
  trajectories: 0
- row: 'beyond: TQC + HER (goal variant), random pairs, issue 18''s three findings together, 5e5 agent-steps'
  experiment: oa_tqc_her_random_recipe_long
  algo: tqc
  agent: results/trained_agents/tqc/oa_tqc_her_random_recipe_long_1/oa_tqc_her_random_recipe_long.zip
  trajectories: 0
- row: 'beyond: the three-findings TQC + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs'
  experiment: oa_tqc_her_random_recipe_long
  algo: tqc
  agent: results/trained_agents/tqc/oa_tqc_her_random_recipe_long_1/oa_tqc_her_random_recipe_long.zip
  env_kwargs: {pairs: fixed}
  trajectories: 0
- row: 'beyond: TD3 + HER (goal variant), the 15 fixed pairs, relabelled transitions ending where their new goal ends them (TerminalHerReplayBuffer)'
  experiment: oa_td3_her_fixed_terminal
  algo: td3
  agent: results/trained_agents/td3/oa_td3_her_fixed_terminal_1/oa_td3_her_fixed_terminal.zip
  trajectories: 0
claims:
- claim: 'issue 18''s target: a HER row succeeds in at least 90% of the random pairs (SAC with the three findings at 5e5 agent-steps, 3 training seeds)'
  metric: success
  a: 'beyond: SAC + HER (goal variant), random pairs, issue 18''s three findings together (the TD3 recipe''s, 5e5 agent-steps): 3 training seeds'
  holds_if: a >= 0.9
- claim: 'issue 18''s target: a HER row succeeds in at least 80% of the fixed pairs (SAC with the three findings at 5e5 agent-steps, trained on random pairs, 3 training seeds)'
  metric: success
  a: 'beyond: the three-findings SAC + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs: 3 training seeds'
  holds_if: a >= 0.8
- claim: 'DDPG succeeds in more than half of its episodes (the seed''s Results, Figs. 8-9; ours with r_goal 100, 3 training seeds)'
  metric: success
  a: 'beyond: DDPG with r_goal 100 (arriving worth about what the approach pays), the 15 fixed pairs: 3 training seeds'
  holds_if: a >= 0.5
- claim: 'beyond: the goal in the robot frame lets TD3 + HER succeed more often on random pairs (3 training seeds against 1)'
  metric: success
  a: 'beyond: TD3 + HER (goal variant), random pairs, the goal''s distance and bearing in the robot frame: 3 training seeds'
  b: TD3 + HER (goal variant), random pairs
  holds_if: a better than b
- claim: 'issue 18''s target: a HER row succeeds in at least 90% of the random pairs (the goal frame, 3 training seeds)'
  metric: success
  a: 'beyond: TD3 + HER (goal variant), random pairs, the goal''s distance and bearing in the robot frame: 3 training seeds'
  holds_if: a >= 0.9
- claim: 'issue 18''s target: a HER row succeeds in at least 90% of the random pairs (the three findings, 3 training seeds)'
  metric: success
  a: 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together (relabelled ends, the goal in the robot frame, gamma 0.99 with a collision costing 150): 3 training seeds'
  holds_if: a >= 0.9
- claim: 'beyond: the three findings together succeed more often on random pairs than the goal frame alone (3 training seeds each)'
  metric: success
  a: 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together (relabelled ends, the goal in the robot frame, gamma 0.99 with a collision costing 150): 3 training seeds'
  b: 'beyond: TD3 + HER (goal variant), random pairs, the goal''s distance and bearing in the robot frame: 3 training seeds'
  holds_if: a better than b
- claim: 'issue 18''s target: a HER row succeeds in at least 80% of the fixed pairs (the three findings, trained on random pairs, training seed 0)'
  metric: success
  a: 'beyond: the three-findings TD3 + HER (trained on random pairs) on the 15 fixed pairs'
  holds_if: a >= 0.8
- claim: 'issue 18''s target: a HER row succeeds in at least 90% of the random pairs (the three findings at 5e5 agent-steps, 3 training seeds)'
  metric: success
  a: 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together, 2.5x the budget (5e5 agent-steps): 3 training seeds'
  holds_if: a >= 0.9
- claim: 'issue 18''s target: a HER row succeeds in at least 80% of the fixed pairs (the three findings at 5e5 agent-steps, trained on random pairs, 3 training seeds)'
  metric: success
  a: 'beyond: the three-findings TD3 + HER at 5e5 agent-steps (trained on random pairs) on the 15 fixed pairs: 3 training seeds'
  holds_if: a >= 0.8
- claim: 'beyond: the three findings succeed more often on random pairs at 5e5 agent-steps than at 2e5 (3 training seeds each)'
  metric: success
  a: 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together, 2.5x the budget (5e5 agent-steps): 3 training seeds'
  b: 'beyond: TD3 + HER (goal variant), random pairs, issue 18''s three findings together (relabelled ends, the goal in the robot frame, gamma 0.99 with a collision costing 150): 3 training seeds'
  holds_if: a better than b
notes: 'Rows beyond the paper. The paper''s DDPG on the 15 fixed pairs, from 3 training seeds, is in seed004_obstacle_avoidance
  (make reproduce-table).

  Success@100 is success over the first 100 test episodes, as the seed counts it (its Figs. 8-9: above
  50% for DDPG). Every learning row trains 2e5 steps (PPO 1e6, oa_ddpg_fixed_slow 3e5, oa_ddpg_fixed_long
  1e6, oa_td3_her_random_recipe_long and oa_sac_her_random_recipe_long 5e5, oa_tqc_her_random_recipe_300k
  3e5) with seed 0 unless its name gives a training seed; the goal variant (HER rows) pays the sparse
  reward 0 at the goal and -1 a step, and a collision costs 50 and ends the episode (the rows of sessions
  18 and 19 below say where theirs differ). The scripted potential field steers from the same 16 sonars
  and the goal''s bearing. oa_ddpg_fixed_slow (beyond) is DDPG with the learning rate of its own paper
  (1e-4) and 3e5 steps; oa_ddpg_fixed_goal100 (beyond, issue 18) is oa_ddpg_fixed with one change, r_goal
  100 instead of 1 (eq. 8 leaves r_goal to us; at 1 arriving is a hundredth of what the approach pays,
  and oa_ddpg_fixed''s timeouts park next to the goal): training seeds 0, 1, 2 in 1824, 2399 and 2389
  s on loaded cores (training success 0.71-0.93 from 30k steps on for seed 0). Test episodes: 500 a row
  (the issue asked for 1000); success@100, the seed''s count, is the first 100 of them. How far an episode
  got when a collision ended it (issue 18): time_to_collision, reach_at_collision (the straight-line distance
  from the start) and progress_at_collision (the share of the start''s distance to the goal closed; negative:
  further away than the start), over the episodes a collision ended. The HER rows'' relabelled goals are
  the positions their episodes reached, so reach_at_collision bounds how far from the start a relabelled
  goal lies in an episode that crashes. make her-goals (results/tables/her_goals_*.md, 100 test episodes
  of each shipped DDPG/TD3+HER agent, greedy actions) measures the same for all of their episodes: for
  the four plain HER rows the median episode gets 0.51-1.03 m from its start, where random pairs start
  at least 2 m from their goal, so HER''s future goals teach hops of about a metre; the union of 100 episodes
  visits 39% of the free 0.25 m cells on the fixed pairs and 77% on the random ones. The rows of session
  18 (issue 18, beyond the paper; 500 test episodes each, the table''s seeds). DDPG at 5x the budget (oa_ddpg_fixed_long,
  1e6 agent-steps, seed 0, 4120 s beside other trainings; its final model) succeeds in 7.8% of the fixed
  pairs, against 44.2% at 2e5: its training success by tenths of the run is 0.51, 0.44, 0.61, 0.47, 0.62,
  0.67, 0.31, 0.48, 0.09, 0.27, so DDPG learns and loses it, and a longer run ends wherever that swing
  leaves it; r_goal 100 (above) is what lifts DDPG. TD3+HER with a collision stopping the robot (oa_td3_her_fixed_stop,
  collision=''stop'', 995 s) never arrives: every test episode runs to the timeout, and no training episode
  succeeded, so a non-terminal collision alone does not let HER learn. TD3+HER given the goal''s distance
  and bearing in the robot frame (oa_td3_her_random_frame, experiments/policies/goal_frame.py, one change
  on oa_td3_her_random; 1133, 1133 and 857 s) succeeds in 48.6% / 53.6% / 41.0% of the random pairs (pooled
  47.7%) against 5.8%; trained on random pairs, seed 0 succeeds in 14.4% of the fixed ones, with collisions
  ending 53.6% of them. The three findings of the issue together (oa_td3_her_random_recipe: the frame,
  relabelled transitions ending where their new goal ends them, TerminalHerReplayBuffer, and gamma 0.99
  with a collision costing 150, above the 1 / (1 - gamma) = 100 of never arriving; 1010 / 825 / 783 s)
  succeed in 73.4% / 60.0% / 69.4% of the random pairs (pooled 67.6%) with collisions ending 2.0% / 15.6%
  / 11.2%, and seed 0 in 56.4% of the fixed pairs (no collision; 43.6% timeouts). Its training success
  was still rising when the 2e5 agent-steps ran out (0.39, 0.64, 0.70, 0.69 in the last four tenths of
  seed 0): a longer budget is the next row.

  The rows of session 19 (issue 18). The recipe at 2.5 times the budget (oa_td3_her_random_recipe_long,
  5e5 agent-steps, one change; training seeds 0 / 1 / 2 in 2113 / 2189 / 2163 s, two trainings at a time)
  succeeds in 97.0% / 81.0% / 92.6% of the random pairs (pooled 90.2%, collisions 8.3%) and, trained on
  random pairs, in 97.8% / 84.2% / 91.2% of the fixed ones (pooled 91.1%): the issue''s HER targets (90%
  random, 80% fixed) are met pooled over the 3 seeds, the random pairs at the bound, and not by training
  seed 1 on random pairs (81.0%, collisions 16.8%). Seed 0''s training success (with its action noise)
  is 0.91-0.95 from 250k agent-steps on, where the 2e5 budget stopped at 0.69. The relabelled ends alone
  (oa_td3_her_fixed_terminal, TerminalHerReplayBuffer, one change on oa_td3_her_fixed, 735 s) never arrive:
  collisions end 81.6% of the episodes, the rest time out. make her-goals over these agents: the ones
  that arrive (frame, recipe, long recipe) get a median 2.50-3.48 m from their start, and their episodes
  visit 79-83% of the free cells; the stop and terminal rows get 0.48 and 0.42 m, 21-25%.

  The rows of session 21 (issue 18). SAC + HER with the TD3 recipe''s three findings (oa_sac_her_random_recipe_long,
  zoo_configs/sac.yml: the frame, TerminalHerReplayBuffer, gamma 0.99 with a collision costing 150, 5e5
  agent-steps on random pairs; training seed 0 in 8674 s beside other trainings) succeeds in 97.8% of
  the random pairs (collisions 1.0%, timeouts 1.2%) and, trained on random pairs, in 100% of the fixed
  ones: on its one training seed SAC meets both HER targets, where TD3''s recipe meets them only pooled
  over 3 seeds. One seed, so no claim compares the two. Training seed 1 (session 30; two chunks, 268k
  agent-steps in 3647 s and the rest resumed with -i and its replay buffer in 2824 s, beside one other
  training each; a HER model could not be resumed before that session) succeeds in 92.0% of the random
  pairs and 91.6% of the fixed ones: pooled over the two seeds SAC meets both HER targets. Training seed
  2 (session 31; two chunks, 265k agent-steps in 4459 s and the rest resumed with -i and its replay buffer
  in 4219 s, beside two or three other trainings) succeeds in 92.0% of the random pairs and 73.6% of the
  fixed ones (collisions 17.2%): pooled over the three seeds SAC meets both HER targets (the claims above),
  the fixed pairs not on seed 2. make her-goals: its episodes get a median 3.52 m from their start and
  visit 77.4% of the free cells, as the TD3 recipe''s (3.48 m, 79.7%).

  The rows of session 23 (issue 18). TQC + HER with the same three findings (oa_tqc_her_random_recipe_300k,
  zoo_configs/tqc.yml: sb3-contrib''s TQC, 2 critics, one gradient step per env step of its 4 copies,
  3e5 agent-steps on random pairs, a budget that fits a session; training seed 0 in 6018 s beside three
  other trainings) succeeds in 81.4% of the random pairs (collisions 18.2%) and, trained on random pairs,
  in 89.6% of the fixed ones: it meets the fixed-pair target (80%) and misses the random-pair one (90%).
  It learnt fastest of the HER rows (training success 0.91 at 48k agent-steps, where SAC''s recipe had
  0.37 at 41k) and then stayed between 0.67 and 0.93 to the end (over 100 training episodes); SAC''s recipe
  at 5e5 agent-steps and twice the gradient steps per env step is the better row. make her-goals: its
  episodes get a median 3.11 m from their start and visit 79.1% of the free cells. One seed, so no claim
  compares it with SAC or TD3. The configured 5e5 row (oa_tqc_her_random_recipe_long, training seed
  0, in three chunks resumed with -i and the saved replay buffer: 1701 s, 2001 s and 536 s, 4238 s in
  all, mostly alone on one core; sessions 32-33) succeeds in 83.2% of the random pairs (collisions 16.4%)
  and 80.2% of the fixed ones: 2.5x the gradient steps moved the random pairs within their interval of
  the 3e5 row and lost 9 points on the fixed ones (collisions 16.8%, most within 0.7 m of the start).
  Its training success stayed at 0.80-0.89 over the last 100 episodes of each chunk. On one training seed
  it meets neither target with margin, and SAC''s recipe (3 seeds) remains the HER row that meets both.

  The rows of session 25 (issue 18). DDPG on the fixed pairs from 3 training seeds: oa_ddpg_fixed from
  seeds 1 and 2 (1928 and 3097 s on loaded cores) succeeds in 25.4% and 5.2%, beside seed 0''s 44.2%,
  so 24.9% pooled: seed 0 was the lucky one, and plain DDPG does not meet the seed''s 50% over seeds.
  One change on it, DDPG''s own two rates (Lillicrap et al. 2016: the actor 1e-4, the critic 1e-3; oa_ddpg_fixed_two_rates,
  the critic''s rate given by qf_learning_rate, experiments/algos/ddpg.py; 2930, 2488 and 1823 s): 12.0%,
  24.4% and 16.4%, pooled 17.6%; the slower actor does not lift DDPG, and its failures are timeouts. progress_at_timeout
  (new this session) says where those timeouts end: the share of the start''s distance to the goal closed
  when the step limit ends the episode, near 100% when the robot parks next to its goal, the failure the
  review found. r_goal 100 (oa_ddpg_fixed_goal100, 94.5% pooled) stays the row that lifts DDPG.'
part: beyond
