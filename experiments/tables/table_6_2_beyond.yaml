table: table_6_2_beyond
part: beyond
title: 'Table 6.2 beyond the thesis: the other tries for three circle robots on the map of Fig. 6.1'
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
  trajectories: 0
- row: 3 circle robots, Fig. 6.1 map, Optuna-tuned weights with Table 6.1's laser penalty (l_neg 0.2),
    resumed from the 9.8M tuned agent to 12.8M agent-steps
  experiment: nav_circle3_fig6_1_tuned_near
  algo: ppo
  agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_near_1/nav_circle3_fig6_1_tuned_near.zip
  paper: *id001
  trajectories: 0
- row: 3 circle robots, Fig. 6.1 map, the same resumed to 15.8M agent-steps
  experiment: nav_circle3_fig6_1_tuned_near
  algo: ppo
  agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_near_2/nav_circle3_fig6_1_tuned_near.zip
  paper: *id001
- row: 3 circle robots, Fig. 6.1 map, Optuna-tuned weights with no laser penalty (l_neg 0), resumed from
    the l_neg 0.2 agent at 12.8M to 15.8M agent-steps
  experiment: nav_circle3_fig6_1_tuned_nolaser
  algo: ppo
  agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_nolaser_1/nav_circle3_fig6_1_tuned_nolaser.zip
  paper: *id001
- row: 3 circle robots, Fig. 6.1 map, Optuna-tuned weights with Table 6.1's laser penalty and direction
    reward (l_neg 0.2, r_dir_max 1), resumed from the l_neg 0.2 agent at 12.8M to 15.8M agent-steps
  experiment: nav_circle3_fig6_1_tuned_heading
  algo: ppo
  agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_heading_1/nav_circle3_fig6_1_tuned_heading.zip
  paper: *id001
- row: 3 circle robots, Fig. 6.1 map (Table 6.1 weights, 6M agent-steps)
  experiment: nav_circle3_fig6_1
  algo: ppo
  agent: results/trained_agents/ppo/nav_circle3_fig6_1_2/nav_circle3_fig6_1.zip
  paper: *id001
- row: 3 circle robots, Fig. 6.1 map, Optuna-tuned weights (3M agent-steps)
  experiment: nav_circle3_fig6_1_tuned
  config: results/optuna/nav_circle3_fig6_1_rewards_best.yml
  algo: ppo
  agent: results/trained_agents/ppo/nav_circle3_fig6_1_tuned_1/nav_circle3_fig6_1_tuned.zip
  paper:
    success: 0.78
    collision_world: 0.0066
    collision_agent: 0.04
    timeout: 0.1733
- row: 3 circle robots, Fig. 6.1 map, reward weights and PPO hyperparameters tuned together (--tune both,
    3M agent-steps)
  experiment: nav_circle3_fig6_1_both_tuned
  config: results/optuna/nav_circle3_fig6_1_both_best.yml
  algo: ppo
  agent: results/trained_agents/ppo/nav_circle3_fig6_1_both_tuned_1/nav_circle3_fig6_1_both_tuned.zip
  paper:
    success: 0.78
    collision_world: 0.0066
    collision_agent: 0.04
    timeout: 0.1733
- row: 3 circle robots, Fig. 6.1 map, eq. 4.5 as printed (per-step distance reward)
  experiment: nav_circle3_fig6_1_printed
  algo: ppo
  agent: results/trained_agents/ppo/nav_circle3_fig6_1_printed_1/nav_circle3_fig6_1_printed.zip
  paper:
    success: 0.78
    collision_world: 0.0066
    collision_agent: 0.04
    timeout: 0.1733
- row: 3 circle robots, Fig. 6.1 map, Table 6.1 weights, 3M agent-steps (PPO, the masked row's peer)
  experiment: nav_circle3_fig6_1
  algo: ppo
  agent: results/trained_agents/ppo/nav_circle3_fig6_1_1/nav_circle3_fig6_1.zip
  paper: *id001
- row: 3 circle robots, Fig. 6.1 map, Table 6.1 weights, 3M agent-steps, finished robots' padding left
    out of PPO's update
  experiment: nav_circle3_fig6_1_masked
  algo: masked_ppo
  agent: results/trained_agents/masked_ppo/nav_circle3_fig6_1_masked_3/nav_circle3_fig6_1_masked.zip
  paper: *id001
notes: 'The rows of table_6_2 (make reproduce-table) and how they trained are described there; the first
  two rows here repeat its faithful row and its best row, which the tries below start from or are compared
  with. With eq. 4.5 as printed (a per-step distance reward, not its step-to-step change) the robots
  learn to hover near the goal. What we tried before these rows: an earlier corridor 220 px wide (robots
  collided at the start; widened); wrapping eq. 3.7''s heading to [-pi, pi) instead of [0, 2 pi) (41%
  success after 1.1M steps either way, so not kept). The --tune both study (results/optuna/nav_circle3_fig6_1_both.db:
  24 trials of 200k agent-steps, reward weights and PPO''s learning rate, entropy, clipping, epochs, GAE
  lambda, gamma and gradient clipping together) found a trial at 48.7% success against the reward study''s
  best 30% at the same trial budget; its row trains that trial''s config for 3M agent-steps, beside the
  reward-tuned row at 3M. Black-death padding: the zero observations and rewards of finished robots took
  43-49% of PPO''s batches in the first rollouts, 26% on average over the first 0.8M agent-steps and 9%
  over the remaining 2.2M (rollout/padding_share in the masked run''s progress.csv). The last row drops
  them from PPO''s update (experiments/algos/masked_ppo.py), trained from scratch with the same seed and
  budget as the row before it: dropping them changed neither the final success nor the learning speed
  (mean evaluation reward during training at 0.5M / 1M / 1.5M / 3M agent-steps: 59.7 / 77.5 / 83.1 / 87.0
  masked against 69.1 / 78.7 / 83.9 / 84.1 unmasked, evaluations.npz of the two runs). An earlier masked
  run, resumed at 0.8M from its checkpoint after a machine restart, had reached only 30.5%; this clean
  rerun replaces it. From the l_neg 0.2 agent at 12.8M: 3M more with l_neg 0.2 (15.8M) gave nothing more;
  dropping the laser penalty (l_neg 0) or restoring Table 6.1''s direction reward (r_dir_max 1) traded
  timeouts for robot-robot collisions and lost success: dead ends.'
