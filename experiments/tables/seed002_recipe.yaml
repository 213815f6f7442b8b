table: seed002_recipe
title: 'Seed 002, Table I''s rows on learners that learned: the dueling network and potential shaping of the paper''s gamma'
source: 'seed 002, Table I (1000 test episodes a row): average team reward, its standard deviation and the share
  of failed episodes; our rows train with two changes beyond the paper (issue 15)'
metrics:
- team_reward
- failure
- success
- ticks
- entered_v
- entered_v_arrivals
headline: [team_reward, failure]
n_episodes: 80
n_parallel: 100
trajectories: 0
curves:
- y: team_reward
  x: steps
  window: 20
  name: team_reward
  title: 'Table I''s rows with the recipe: the paper''s team reward per training episode (mean of 20)'
rows:
- row: '1. baseline, DQN + recipe'
  curve_label: 'DQN, seed 0'
  experiment: ct_dqn_baseline_dueling_progress
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_dueling_progress_1/best_model.zip
- row: '1. baseline, DQN + recipe: training seed 1'
  curve_label: 'DQN, seed 1'
  experiment: ct_dqn_baseline_dueling_progress
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_dueling_progress_2/best_model.zip
- row: '1. baseline, DQN + recipe: training seed 2'
  curve_label: 'DQN, seed 2'
  experiment: ct_dqn_baseline_dueling_progress
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_dueling_progress_3/best_model.zip
- row: '1. baseline, DQN + recipe: 3 training seeds'
  experiment: ct_dqn_baseline_dueling_progress
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_dueling_progress_1/best_model.zip
  pool:
  - '1. baseline, DQN + recipe'
  - '1. baseline, DQN + recipe: training seed 1'
  - '1. baseline, DQN + recipe: training seed 2'
  paper:
    team_reward: -1787.7
    failure: 0.0
  paper_std:
    team_reward: 158.1
- row: '1c. baseline, DQN + recipe + cos(goal angle) (beyond, issue 15)'
  experiment: ct_dqn_baseline_dueling_progress_cos
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_dueling_progress_cos_1/best_model.zip
- row: '1c. baseline, DQN + recipe + cos(goal angle) (beyond, issue 15): training seed 1'
  experiment: ct_dqn_baseline_dueling_progress_cos
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_dueling_progress_cos_2/best_model.zip
- row: '1c. baseline, DQN + recipe + cos(goal angle) (beyond, issue 15): training seed 2'
  experiment: ct_dqn_baseline_dueling_progress_cos
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_dueling_progress_cos_3/best_model.zip
- row: '1c. baseline, DQN + recipe + cos(goal angle) (beyond, issue 15): 3 training seeds'
  experiment: ct_dqn_baseline_dueling_progress_cos
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_dueling_progress_cos_1/best_model.zip
  pool:
  - '1c. baseline, DQN + recipe + cos(goal angle) (beyond, issue 15)'
  - '1c. baseline, DQN + recipe + cos(goal angle) (beyond, issue 15): training seed 1'
  - '1c. baseline, DQN + recipe + cos(goal angle) (beyond, issue 15): training seed 2'
  paper:
    team_reward: -1787.7
    failure: 0.0
  paper_std:
    team_reward: 158.1
- row: '1q. baseline, QR-DQN (25 quantiles) + potential shaping + cos(goal angle) (beyond, issue 18)'
  curve_label: 'QR-DQN, seed 0'
  experiment: ct_qrdqn_baseline_progress_cos
  algo: qrdqn
  agent: results/trained_agents/qrdqn/ct_qrdqn_baseline_progress_cos_1/best_model.zip
- row: '1q. baseline, QR-DQN (25 quantiles) + potential shaping + cos(goal angle) (beyond, issue 18): training seed 1'
  curve_label: 'QR-DQN, seed 1'
  experiment: ct_qrdqn_baseline_progress_cos
  algo: qrdqn
  agent: results/trained_agents/qrdqn/ct_qrdqn_baseline_progress_cos_2/best_model.zip
- row: '1q. baseline, QR-DQN (25 quantiles) + potential shaping + cos(goal angle) (beyond, issue 18): training seed 2'
  curve_label: 'QR-DQN, seed 2'
  experiment: ct_qrdqn_baseline_progress_cos
  algo: qrdqn
  agent: results/trained_agents/qrdqn/ct_qrdqn_baseline_progress_cos_3/best_model.zip
- row: '1q. baseline, QR-DQN (25 quantiles) + potential shaping + cos(goal angle) (beyond, issue 18): 3 training seeds'
  experiment: ct_qrdqn_baseline_progress_cos
  algo: qrdqn
  agent: results/trained_agents/qrdqn/ct_qrdqn_baseline_progress_cos_1/best_model.zip
  pool:
  - '1q. baseline, QR-DQN (25 quantiles) + potential shaping + cos(goal angle) (beyond, issue 18)'
  - '1q. baseline, QR-DQN (25 quantiles) + potential shaping + cos(goal angle) (beyond, issue 18): training seed 1'
  - '1q. baseline, QR-DQN (25 quantiles) + potential shaping + cos(goal angle) (beyond, issue 18): training seed 2'
  paper:
    team_reward: -1787.7
    failure: 0.0
  paper_std:
    team_reward: 158.1
- row: '2. baseline, DDQN + recipe'
  curve_label: 'DDQN, seed 0'
  experiment: ct_ddqn_baseline_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_progress_1/best_model.zip
  trajectories: 3
- row: '2. baseline, DDQN + recipe: training seed 1'
  curve_label: 'DDQN, seed 1'
  experiment: ct_ddqn_baseline_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_progress_2/best_model.zip
- row: '2. baseline, DDQN + recipe: training seed 2'
  curve_label: 'DDQN, seed 2'
  experiment: ct_ddqn_baseline_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_progress_3/best_model.zip
- row: '2. baseline, DDQN + recipe: 3 training seeds'
  experiment: ct_ddqn_baseline_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_progress_1/best_model.zip
  pool:
  - '2. baseline, DDQN + recipe'
  - '2. baseline, DDQN + recipe: training seed 1'
  - '2. baseline, DDQN + recipe: training seed 2'
  paper:
    team_reward: -2219
    failure: 0.0
  paper_std:
    team_reward: 404.0
- row: '3. baseline, DDQN + horizon + recipe'
  curve_label: 'DDQN + horizon, seed 0'
  experiment: ct_ddqn_horizon_baseline_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_baseline_dueling_progress_1/best_model.zip
- row: '3. baseline, DDQN + horizon + recipe: training seed 1'
  curve_label: 'DDQN + horizon, seed 1'
  experiment: ct_ddqn_horizon_baseline_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_baseline_dueling_progress_2/best_model.zip
- row: '3. baseline, DDQN + horizon + recipe: training seed 2'
  curve_label: 'DDQN + horizon, seed 2'
  experiment: ct_ddqn_horizon_baseline_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_baseline_dueling_progress_3/best_model.zip
- row: '3. baseline, DDQN + horizon + recipe: 3 training seeds'
  experiment: ct_ddqn_horizon_baseline_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_baseline_dueling_progress_1/best_model.zip
  pool:
  - '3. baseline, DDQN + horizon + recipe'
  - '3. baseline, DDQN + horizon + recipe: training seed 1'
  - '3. baseline, DDQN + horizon + recipe: training seed 2'
  paper:
    team_reward: -2162
    failure: 0.0
  paper_std:
    team_reward: 163.9
- row: '4. 2 obstacles, DDQN + recipe'
  curve_label: '2 obstacles DDQN, seed 0'
  experiment: ct_ddqn_obstacles_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_obstacles_dueling_progress_1/best_model.zip
- row: '4. 2 obstacles, DDQN + recipe: training seed 1'
  curve_label: '2 obstacles DDQN, seed 1'
  experiment: ct_ddqn_obstacles_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_obstacles_dueling_progress_2/best_model.zip
- row: '4. 2 obstacles, DDQN + recipe: training seed 2'
  curve_label: '2 obstacles DDQN, seed 2'
  experiment: ct_ddqn_obstacles_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_obstacles_dueling_progress_3/best_model.zip
- row: '4. 2 obstacles, DDQN + recipe: 3 training seeds'
  experiment: ct_ddqn_obstacles_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_obstacles_dueling_progress_1/best_model.zip
  pool:
  - '4. 2 obstacles, DDQN + recipe'
  - '4. 2 obstacles, DDQN + recipe: training seed 1'
  - '4. 2 obstacles, DDQN + recipe: training seed 2'
  paper:
    team_reward: -2187.8
    failure: 0.032
  paper_std:
    team_reward: 1522.3
- row: '4c. 2 obstacles, DDQN + recipe + cos(goal angle) (beyond, issue 15)'
  experiment: ct_ddqn_obstacles_dueling_progress_cos
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_obstacles_dueling_progress_cos_1/best_model.zip
- row: '4c. 2 obstacles, DDQN + recipe + cos(goal angle) (beyond, issue 15): training seed 1'
  experiment: ct_ddqn_obstacles_dueling_progress_cos
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_obstacles_dueling_progress_cos_2/best_model.zip
- row: '4c. 2 obstacles, DDQN + recipe + cos(goal angle) (beyond, issue 15): training seed 2'
  experiment: ct_ddqn_obstacles_dueling_progress_cos
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_obstacles_dueling_progress_cos_3/best_model.zip
- row: '4c. 2 obstacles, DDQN + recipe + cos(goal angle) (beyond, issue 15): 3 training seeds'
  experiment: ct_ddqn_obstacles_dueling_progress_cos
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_obstacles_dueling_progress_cos_1/best_model.zip
  pool:
  - '4c. 2 obstacles, DDQN + recipe + cos(goal angle) (beyond, issue 15)'
  - '4c. 2 obstacles, DDQN + recipe + cos(goal angle) (beyond, issue 15): training seed 1'
  - '4c. 2 obstacles, DDQN + recipe + cos(goal angle) (beyond, issue 15): training seed 2'
  paper:
    team_reward: -2187.8
    failure: 0.032
  paper_std:
    team_reward: 1522.3
- row: 'check: 2 obstacles, DQN + recipe (the paper: DQN fails to learn here)'
  curve_label: '2 obstacles DQN, seed 0'
  experiment: ct_dqn_obstacles_dueling_progress
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_obstacles_dueling_progress_1/best_model.zip
- row: 'check: 2 obstacles, DQN + recipe: training seed 1'
  curve_label: '2 obstacles DQN, seed 1'
  experiment: ct_dqn_obstacles_dueling_progress
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_obstacles_dueling_progress_2/best_model.zip
- row: 'check: 2 obstacles, DQN + recipe: training seed 2'
  curve_label: '2 obstacles DQN, seed 2'
  experiment: ct_dqn_obstacles_dueling_progress
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_obstacles_dueling_progress_3/best_model.zip
- row: 'check: 2 obstacles, DQN + recipe: 3 training seeds'
  experiment: ct_dqn_obstacles_dueling_progress
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_obstacles_dueling_progress_1/best_model.zip
  pool:
  - 'check: 2 obstacles, DQN + recipe (the paper: DQN fails to learn here)'
  - 'check: 2 obstacles, DQN + recipe: training seed 1'
  - 'check: 2 obstacles, DQN + recipe: training seed 2'
- row: '5. 2 obstacles, DDQN + horizon + recipe'
  curve_label: '2 obstacles horizon, seed 0'
  experiment: ct_ddqn_horizon_obstacles_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_obstacles_dueling_progress_1/best_model.zip
- row: '5. 2 obstacles, DDQN + horizon + recipe: training seed 1'
  curve_label: '2 obstacles horizon, seed 1'
  experiment: ct_ddqn_horizon_obstacles_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_obstacles_dueling_progress_2/best_model.zip
- row: '5. 2 obstacles, DDQN + horizon + recipe: training seed 2'
  curve_label: '2 obstacles horizon, seed 2'
  experiment: ct_ddqn_horizon_obstacles_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_obstacles_dueling_progress_3/best_model.zip
- row: '5. 2 obstacles, DDQN + horizon + recipe: 3 training seeds'
  experiment: ct_ddqn_horizon_obstacles_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_obstacles_dueling_progress_1/best_model.zip
  pool:
  - '5. 2 obstacles, DDQN + horizon + recipe'
  - '5. 2 obstacles, DDQN + horizon + recipe: training seed 1'
  - '5. 2 obstacles, DDQN + horizon + recipe: training seed 2'
  paper:
    team_reward: -2563.1
    failure: 0.045
  paper_std:
    team_reward: 1890.9
- row: '6. 2 obstacles, DDQN + horizon + recipe, directed (right) messages'
  curve_label: 'directed messages, seed 0'
  experiment: ct_msg_directed_obstacles_dueling_progress
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_directed_obstacles_dueling_progress_1/best_model.zip
- row: '6. 2 obstacles, DDQN + horizon + recipe, directed (right) messages: training seed 1'
  curve_label: 'directed messages, seed 1'
  experiment: ct_msg_directed_obstacles_dueling_progress
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_directed_obstacles_dueling_progress_2/best_model.zip
- row: '6. 2 obstacles, DDQN + horizon + recipe, directed (right) messages: training seed 2'
  curve_label: 'directed messages, seed 2'
  experiment: ct_msg_directed_obstacles_dueling_progress
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_directed_obstacles_dueling_progress_3/best_model.zip
- row: '6. 2 obstacles, DDQN + horizon + recipe, directed (right) messages: 3 training seeds'
  experiment: ct_msg_directed_obstacles_dueling_progress
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_directed_obstacles_dueling_progress_1/best_model.zip
  pool:
  - '6. 2 obstacles, DDQN + horizon + recipe, directed (right) messages'
  - '6. 2 obstacles, DDQN + horizon + recipe, directed (right) messages: training seed 1'
  - '6. 2 obstacles, DDQN + horizon + recipe, directed (right) messages: training seed 2'
  paper:
    team_reward: -2496.3
    failure: 0.033
  paper_std:
    team_reward: 2665.9
- row: '7. 2 obstacles, DDQN + horizon + recipe, undirected (neighbour) messages'
  curve_label: 'undirected messages, seed 0'
  experiment: ct_msg_undirected_obstacles_dueling_progress
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_undirected_obstacles_dueling_progress_1/best_model.zip
- row: '7. 2 obstacles, DDQN + horizon + recipe, undirected (neighbour) messages: training seed 1'
  curve_label: 'undirected messages, seed 1'
  experiment: ct_msg_undirected_obstacles_dueling_progress
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_undirected_obstacles_dueling_progress_2/best_model.zip
- row: '7. 2 obstacles, DDQN + horizon + recipe, undirected (neighbour) messages: training seed 2'
  curve_label: 'undirected messages, seed 2'
  experiment: ct_msg_undirected_obstacles_dueling_progress
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_undirected_obstacles_dueling_progress_3/best_model.zip
- row: '7. 2 obstacles, DDQN + horizon + recipe, undirected (neighbour) messages: 3 training seeds'
  experiment: ct_msg_undirected_obstacles_dueling_progress
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_undirected_obstacles_dueling_progress_1/best_model.zip
  pool:
  - '7. 2 obstacles, DDQN + horizon + recipe, undirected (neighbour) messages'
  - '7. 2 obstacles, DDQN + horizon + recipe, undirected (neighbour) messages: training seed 1'
  - '7. 2 obstacles, DDQN + horizon + recipe, undirected (neighbour) messages: training seed 2'
  paper:
    team_reward: -3786.1
    failure: 0.054
  paper_std:
    team_reward: 1842.5
- row: '8. non-convex, DDQN + recipe'
  curve_label: 'non-convex DDQN, seed 0'
  experiment: ct_ddqn_nonconvex_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_dueling_progress_1/best_model.zip
  trajectories: 3
- row: '8. non-convex, DDQN + recipe: training seed 1'
  curve_label: 'non-convex DDQN, seed 1'
  experiment: ct_ddqn_nonconvex_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_dueling_progress_2/best_model.zip
  trajectories: 3
- row: '8. non-convex, DDQN + recipe: training seed 2'
  curve_label: 'non-convex DDQN, seed 2'
  experiment: ct_ddqn_nonconvex_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_dueling_progress_3/best_model.zip
  trajectories: 3
- row: '8. non-convex, DDQN + recipe: 3 training seeds'
  experiment: ct_ddqn_nonconvex_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_dueling_progress_1/best_model.zip
  pool:
  - '8. non-convex, DDQN + recipe'
  - '8. non-convex, DDQN + recipe: training seed 1'
  - '8. non-convex, DDQN + recipe: training seed 2'
  paper:
    team_reward: -4472.8
    failure: 0.027
  paper_std:
    team_reward: 1180.0
claims:
- claim: DDQN learns more stably than DQN (Figs. 4-5)
  metric: team_reward
  a: '2. baseline, DDQN + recipe: 3 training seeds'
  b: '1. baseline, DQN + recipe: 3 training seeds'
  holds_if: a <= b
  stat: training_std
- claim: at test, DQN's team reward varies less than DDQN's on the baseline (the paper's surprise)
  metric: team_reward
  a: '1. baseline, DQN + recipe: 3 training seeds'
  b: '2. baseline, DDQN + recipe: 3 training seeds'
  holds_if: a <= b
  stat: std
- claim: horizon learning does not help (baseline)
  metric: failure
  a: '3. baseline, DDQN + horizon + recipe: 3 training seeds'
  b: '2. baseline, DDQN + recipe: 3 training seeds'
  holds_if: a not better than b
- claim: horizon learning does not help (baseline, the team reward)
  metric: team_reward
  a: '3. baseline, DDQN + horizon + recipe: 3 training seeds'
  b: '2. baseline, DDQN + recipe: 3 training seeds'
  holds_if: a not better than b
- claim: DQN fails to learn with 2 obstacles (half of its test episodes or more fail; 3 training seeds)
  metric: failure
  a: 'check: 2 obstacles, DQN + recipe: 3 training seeds'
  holds_if: a >= 0.5
- claim: DDQN brings the object home past the V in most episodes (the paper's 2.7% failure)
  metric: failure
  a: '8. non-convex, DDQN + recipe: 3 training seeds'
  holds_if: a <= 0.5
- claim: the non-convex DDQN goes round the V rather than into its pocket
  metric: entered_v
  a: '8. non-convex, DDQN + recipe: 3 training seeds'
  holds_if: a <= 0.1
- claim: the non-convex DDQN's arrivals go round the V rather than escaping its pocket
  metric: entered_v_arrivals
  a: '8. non-convex, DDQN + recipe: 3 training seeds'
  holds_if: a <= 0.1
- claim: horizon learning does not help (2 obstacles; 3 training seeds against 3)
  metric: failure
  a: '5. 2 obstacles, DDQN + horizon + recipe: 3 training seeds'
  b: '4. 2 obstacles, DDQN + recipe: 3 training seeds'
  holds_if: a not better than b
- claim: directed messages do not help (2 obstacles; 3 training seeds against 3)
  metric: failure
  a: '6. 2 obstacles, DDQN + horizon + recipe, directed (right) messages: 3 training seeds'
  b: '5. 2 obstacles, DDQN + horizon + recipe: 3 training seeds'
  holds_if: a not better than b
- claim: directed messages do not help (2 obstacles, the team reward; 3 training seeds against 3)
  metric: team_reward
  a: '6. 2 obstacles, DDQN + horizon + recipe, directed (right) messages: 3 training seeds'
  b: '5. 2 obstacles, DDQN + horizon + recipe: 3 training seeds'
  holds_if: a not better than b
- claim: undirected messages do not help (2 obstacles; 3 training seeds against 3)
  metric: failure
  a: '7. 2 obstacles, DDQN + horizon + recipe, undirected (neighbour) messages: 3 training seeds'
  b: '5. 2 obstacles, DDQN + horizon + recipe: 3 training seeds'
  holds_if: a not better than b
- claim: undirected messages do not help (2 obstacles, the team reward; 3 training seeds against 3)
  metric: team_reward
  a: '7. 2 obstacles, DDQN + horizon + recipe, undirected (neighbour) messages: 3 training seeds'
  b: '5. 2 obstacles, DDQN + horizon + recipe: 3 training seeds'
  holds_if: a not better than b
- claim: 'issue 15''s target, not the paper''s: the baseline DQN fails <= 5% of the test episodes (the recipe; 3 training seeds)'
  metric: failure
  a: '1. baseline, DQN + recipe: 3 training seeds'
  holds_if: a <= 0.05
- claim: 'issue 15''s target, not the paper''s: the baseline DQN fails <= 5% of the test episodes (the recipe + cos(goal angle); 3 training seeds)'
  metric: failure
  a: '1c. baseline, DQN + recipe + cos(goal angle) (beyond, issue 15): 3 training seeds'
  holds_if: a <= 0.05
- claim: 'issue 15''s target, not the paper''s: the 2-obstacle DDQN fails <= 10% of the test episodes (the recipe; 3 training seeds)'
  metric: failure
  a: '4. 2 obstacles, DDQN + recipe: 3 training seeds'
  holds_if: a <= 0.1
- claim: 'issue 15''s target, not the paper''s: the 2-obstacle DDQN fails <= 10% of the test episodes (the recipe + cos(goal angle); 3 training seeds)'
  metric: failure
  a: '4c. 2 obstacles, DDQN + recipe + cos(goal angle) (beyond, issue 15): 3 training seeds'
  holds_if: a <= 0.1
- claim: 'beyond the paper: cos(goal angle) in the observation lowers the 2-obstacle DDQN''s failure (3 training seeds against 3)'
  metric: failure
  a: '4c. 2 obstacles, DDQN + recipe + cos(goal angle) (beyond, issue 15): 3 training seeds'
  b: '4. 2 obstacles, DDQN + recipe: 3 training seeds'
  holds_if: a better than b
- claim: 'beyond the paper: cos(goal angle) in the observation lowers the baseline DQN''s failure (3 training seeds against 3)'
  metric: failure
  a: '1c. baseline, DQN + recipe + cos(goal angle) (beyond, issue 15): 3 training seeds'
  b: '1. baseline, DQN + recipe: 3 training seeds'
  holds_if: a better than b
- claim: 'beyond the paper: the distributional QR-DQN brings a higher team reward than the dueling DQN, both with potential shaping and cos(goal angle) (3 training seeds against 3)'
  metric: team_reward
  a: '1q. baseline, QR-DQN (25 quantiles) + potential shaping + cos(goal angle) (beyond, issue 18): 3 training seeds'
  b: '1c. baseline, DQN + recipe + cos(goal angle) (beyond, issue 15): 3 training seeds'
  holds_if: a better than b
- claim: 'beyond the paper: the distributional QR-DQN fails less than the dueling DQN, both with potential shaping and cos(goal angle) (3 training seeds against 3)'
  metric: failure
  a: '1q. baseline, QR-DQN (25 quantiles) + potential shaping + cos(goal angle) (beyond, issue 18): 3 training seeds'
  b: '1c. baseline, DQN + recipe + cos(goal angle) (beyond, issue 15): 3 training seeds'
  holds_if: a better than b
notes: >-
  Issue 15's recipe for the transport learners, found by diagnosis (zoo_configs/ddqn.yml
  says each step): the baseline DDQN of Table I (row 2) learns and then loses it, and the
  dueling network (experiments/policies/dueling.py, Wang et al. 2016 eq. 9) does too; the
  training log by tenths (python -m experiments.analysis.transport ... --run <run>) shows
  how: the episodes of the loss time out at 4500 ticks while the object still moves
  towards the goal (-1.12 to -1.19 a tick against standing still's -2), so the team slowed
  down. The paper's reward, -2 + cos(alpha) a tick, pays direction, not speed, and with our
  gamma of 0.995 arriving 100 ticks earlier is worth 0.4 at the start state, below the
  network's error. The recipe adds the env's potential shaping with the paper's gamma
  (F = 0.99997 Phi(s') - Phi(s), Phi minus the object's path to the goal in ticks at
  v_max, round the V where there is one; Ng, Harada and Russell 1999 eq. 2), learned at
  gamma 0.995: carrying at full speed earns about +1 a tick, so speed is paid on every
  decision, and the optimal policies of the paper's nearly undiscounted objective are
  unchanged. Everything else is Table I's config (8 env copies, 8M agent-steps, lr 1e-4
  RMSprop, the best of the last 20 checkpoints on validation episodes by the paper's team
  reward); the table reports the paper's reward, not the shaped one. Test episodes: Table
  I's seeds (1000000...1000079). Beyond the paper in two ways, so these rows sit beside
  Table I's, not in it. What each row's training did (tenths of its training episodes, the
  transport diagnosis's table): the baseline DDQN seeds arrive in 91%, 100% and 92% of the
  last tenth's episodes (1243, 1245, 1285 s, two at a time), the DQN seeds in 100%, 98% and
  79% (1367, 1510, 1468 s; seed 2 still learning at the end: 42-51% in tenths 7-9, and the
  pooled DQN row misses issue 15's target of 5% failure, where the DDQN row just meets it,
  not on every seed); the one change a row behind the recipe, and the dueling
  network's own rows, are in seed002_baseline_tries. With 2 obstacles (row 4) two
  training seeds of three learn: seeds 1 and 2 arrive in 73% and 92% of their last
  tenth's training episodes (1680 and 1899 s) and fail 1.25% and 10% of the test
  episodes (issue 15's target: 10%), while seed 0 (1500 s) never had a training episode
  arrive, and its chosen checkpoint moves the object 0.05 m in 4500 test ticks: it never
  learned to carry (it does not get stuck at a cylinder; Q at the start state -194 at 8M
  agent-steps against -104 for the baseline's seed 0; seed 0 is also the slow seed on the
  baseline: 3-5% arrivals in tenths 2-4, 31% in the fifth). So the pooled row (37.1%) is
  one failed training in three, not a third of each agent's episodes. On the V (row 8)
  the recipe passes the V in 2 trainings of 3 (the paper: once in 10; Table I's row 8
  without the recipe: 0 in 4): seeds 1 and 2 arrive in 42-58% and 51-76% of their
  training episodes from the fourth and the second tenth (1820 and 1988 s) and fail
  46.25% and 65% of the test episodes; seed 0 learns to carry fast and into the trap
  (training arrivals 12% around 4M agent-steps, 0% in the last three tenths, the share
  of episodes entering the V's pocket growing from 0 to 41-59%, although Phi, the path
  round the V's open ends, falls as the object goes deeper into the pocket) and fails
  88.75%. Every seed's object enters the pocket in 26-38% of the test episodes, so the
  claim that the team goes round the V rather than into it does not hold as the table
  counts it (entered_v: every episode); the episodes that arrive went round it
  (entered_v_arrivals, the share of the arrivals that entered the pocket), so the paper's
  reading, a solution going round the V rather than escaping it, is the second claim. The shaped row of Table I
  (learned at the paper's gamma with the plain network) passes the V in 45% of its test
  episodes. Horizon learning with the recipe (row 3, the baseline; runs of 10 consecutive
  transitions, 2629, 2700 and 2059 s beside other trainings): seeds 0 and 1 learn (96% and
  99% arrivals in the last tenth) and fail 8.75% and 1.25% of the test episodes, seed 2
  never does (at most 5% arrivals in a tenth) and fails 97.5%; so horizon learning does
  not help, as the paper says, and the pooled rows' gap (35.8% against 5.0%) is one
  training that never started carrying, as with seed 0 of row 4: with the recipe, 2 of the
  12 trainings here never learned to carry. The paper's claim that DQN fails with
  obstacles is checked on 3 DQN trainings with the recipe (seeds 0, 1, 2: 1130, 3899 and
  3067 s, the last two beside three other trainings): it does not hold. Every seed learns
  to carry past the 2 obstacles (training arrivals in the last tenth 97%, 94%, 91%) and
  fails 6.25%, 2.5% and 6.25% of the test episodes (pooled 5.0%, team reward -2232), where
  the DDQN row fails 100%, 1.25% and 10%. Rows 5-7 with the recipe (2 obstacles: horizon
  learning, then directed and undirected messages; MessageDDQN with the dueling network,
  one V and each head's advantages centred): row 5 has 3 training seeds (0, 1, 2: 3215,
  4374 and 4090 s beside two to six other processes), rows 6 and 7 too (seeds 0, 1, 2:
  3664 / 4368 / 2329 and 3728 / 4330 / 2307 s, the seed 2 pair beside two other
  trainings), so the message claims compare 3 runs against 3.
  Training arrivals by tenths, seeds 0, 1, 2:
  horizon 0, 5, 13, 30, 33, 41, 54, 65, 83, 89%; 0, 4, 7, 7, 0, 4, 4, 11, 16, 24%; and 0,
  18, 48, 48, 86, 80, 86, 75, 84, 81% (seed 2 fails 8.75% of the test episodes, pooled
  41.7% against row 4's 37.1%: horizon learning does not help, on 3 seeds against 3);
  directed messages 0% in every tenth (the team's reward a tick rising from -1.96 to
  -1.29: it carries towards the goal and never arrives), 0% in tenths 1-7, then 24,
  44, 38%, and 0, 4, 8, 43, 31, 39, 57, 53, 75, 67% (seed 2, which fails 41.25% of the
  test episodes where seeds 0 and 1 fail all of them); undirected messages 0, 18, 9, 55,
  55, 30, 34, 38, 54, 48%, 0% in every tenth, and 0% in tenths 1-8, then 7, 11% (seed 2,
  failing every test episode). Which message row learns to carry swaps between the seeds: a seed lottery as
  far as measured. Rows 1c and 4c (beyond the paper) are rows 1 and 4 with one change, cos(goal angle) appended to each
  robot's observation (the env's goal_cos; zoo_configs/dqn.yml ct_dqn_baseline_dueling_progress_cos,
  zoo_configs/ddqn.yml ct_ddqn_obstacles_dueling_progress_cos): the front robot's goal angle sits at the
  +-pi wrap, where it flips sign under the slightest turn while its role, reversing, does not, and a
  wheel speed of v_max cos(goal angle) is the whole policy of a scripted team that succeeds on every
  seed. Trained from seeds 0, 1 and 2 (8M agent-steps; DQN 1592, 2172 and 1696 s, DDQN 1769, 1797 and
  2235 s, beside three to five other trainings), every training carries the object home early and
  keeps it: training arrivals by tenths, DQN seeds 0, 1, 2 64, 98, then 100%; 92, then 100%; 85, then
  100% (row 1: 0, 0, 36, 90, 91, 99, ...; 14, 17, 55, 43, 62, 78, 94, ...; 7, 22, 73, 40, 56, 75, 45,
  45, 50, 79%), 2-obstacle DDQN 21, 62, 88, then 93-99%; 75, then 93-99%; 78, then 95-98% (row 4: 0%
  in every tenth; 41, 81, 72, 79, 81, then 90-96%; 19, 75, 17, 13, 68, then 88-95%). At test the baseline DQN fails 0%, 8.75% and 0% (pooled 2.92%, issue 15's
  target of 5% met, where row 1 fails 10.8%) with a pooled team reward of -1286 (the paper's DQN -1788),
  and the 2-obstacle DDQN 2.5%, 1.25% and 1.25% (pooled 1.67%, within the interval of the paper's 3.2%;
  issue 15's 10% met on every seed, where row 4 fails 37.1%) with -1846 (the paper's -2188). Both rows'
  intervals lie wholly below their recipe rows' (the two claims marked beyond the paper). Not tried:
  the change on the other rows (the DDQN baseline, horizon learning, messages, the V), which would need
  their 12 trainings again. results/figures/ct_ddqn_obstacles_dueling_progress_cos.gif (make gifs) plays
  row 4c's seed-0 agent on its first seeded episode: the team carries the object home in 1722 ticks. Row 1q (beyond the paper, issue 18): sb3-contrib's distributional QR-DQN (Dabney et al. 2018; 25 quantiles of each action's return, the plain 64-128 network, as QR-DQN has no dueling head) on row 1c's env, with the DQN recipe's settings otherwise (zoo_configs/qrdqn.yml ct_qrdqn_baseline_progress_cos; its loss computed by experiments/algos/qrdqn.py, sb3-contrib's to the last bit at a third of the cost). Trained from seeds 0, 1 and 2 (8M agent-steps, 6284, 6196 and 6206 s, the three at once on 2 cores), training arrivals by tenths 51, 93, then 99-100%; 82, 100, 90, 89, 91, 96, then 100%; 84, then 100%. At test every seed fails 0% and the team reward is -990, -1095 and -1025 (pooled -1037 [-1053, -1020]), where row 1c's seeds give -1150, -1570 and -1130 (pooled -1286): QR-DQN's worst training seed is above the dueling DQN's best, so the claim of a higher team reward holds across the seeds as well as on the pooled intervals; the failure claim does not (0% against 2.9%, intervals overlapping at 80 episodes a seed). QR-DQN differs from row 1c in two ways at once (the distributional loss and no dueling head), so the table does not say which of them brings the gain.
part: beyond
