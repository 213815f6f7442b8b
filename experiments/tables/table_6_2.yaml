table: table_6_2
title: 'Table 6.2: three circle robots on the map of Fig. 6.1'
source: 'seed 001 (Bekbolinov 2024), Table 6.2: 100 episodes after 1300 epochs'
metrics:
- success
- collision_world
- collision_agent
- timeout
rows:
- row: '3 circle robots, Fig. 6.1 map: the faithful row (Table 6.1 weights, the thesis budget of 9.8M
    agent-steps)'
  experiment: nav_circle3_fig6_1
  algo: ppo
  agent: results/trained_agents/ppo/nav_circle3_fig6_1_3/nav_circle3_fig6_1.zip
  paper: &id001
    success: 0.78
    collision_world: 0.0066
    collision_agent: 0.04
    timeout: 0.1733
- row: 3 circle robots, Fig. 6.1 map, Optuna-tuned weights, 9.8M agent-steps
  experiment: nav_circle3_fig6_1_tuned
  config: results/optuna/nav_circle3_fig6_1_rewards_best.yml
  algo: ppo
  agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_2/nav_circle3_fig6_1_tuned.zip
  paper: *id001
- row: 3 circle robots, Fig. 6.1 map, Optuna-tuned weights resumed to 12.8M agent-steps (the budget's
    control for the rows below)
  experiment: nav_circle3_fig6_1_tuned
  config: results/optuna/nav_circle3_fig6_1_rewards_best.yml
  algo: ppo
  agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_3/nav_circle3_fig6_1_tuned.zip
  paper: *id001
- row: 3 circle robots, Fig. 6.1 map, Optuna-tuned weights with Table 6.1's laser penalty (l_neg 0.2),
    resumed from the 9.8M tuned agent to 12.8M agent-steps
  experiment: nav_circle3_fig6_1_tuned_near
  algo: ppo
  agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_near_1/nav_circle3_fig6_1_tuned_near.zip
  paper: *id001
notes: 'Map: the thesis''s Fig. 6.1 is not published in enough detail; ours is a corridor 300 px wide
  (the thin part) opening into a room (the thick part), robots 90 px apart, goals in random order. The
  first row trains with eq. 4.5''s step-to-step change and Table 6.1''s weights, resumed in chunks to
  the thesis''s budget (1300 epochs x 20 envs x 126 steps x 3 robots, about 9.8M agent-steps). The second
  trains the same budget with the reward weights of the best trial of the Optuna study in results/optuna/
  (tuned at 200k agent-steps a trial; results/optuna/optuna_fig6_1.md compares the two at 3M).
  Where the tuned row loses its time (make time-loss, results/tables/time_loss_nav_circle3_fig6_1_tuned.md):
  every failure is a timeout, and the robots that time out are the ones whose straight start-goal path
  crosses the others'' (none of the robots with no crossing times out, 48.5% of those crossing both others
  do), driving round the pack in their lane; the Optuna weights'' laser penalty (l_neg 1.93, ten times
  Table 6.1''s 0.2) punishes passing close to another robot. Resumed from the 9.8M tuned agent for 3M
  agent-steps, the same weights with l_neg back at 0.2 moved the number (last row; 39.4% of the robots
  crossing both others time out), while the same 3M with the Optuna weights unchanged did not (the 12.8M
  control row): the laser penalty, not the budget. The faithful row falls short of the thesis''s success
  and the tuned rows pass it; the issue''s 90% is not reached. Every other try on this map (eq. 4.5 as printed, on which the robots hover near
  the goal; the 3M and 6M rows; reward weights and PPO''s hyperparameters tuned together; finished robots''
  padding left out of PPO''s update; 15.8M agent-steps; l_neg 0; Table 6.1''s direction reward) is a
  row of table_6_2_beyond, and the recurrent and curriculum rows are in seed001_memory (both made by make
  reproduce-beyond).'
