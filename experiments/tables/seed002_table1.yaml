table: seed002_table1
title: 'Seed 002 Table I: four robots gripping an object, baseline / obstacles / non-convex V'
source: 'seed 002, Table I (1000 test episodes a row): average team reward, its standard deviation and the share
  of failed episodes'
metrics:
- team_reward
- failure
- success
- ticks
- entered_v
n_episodes: 80
n_parallel: 100
trajectories: 3
curves:
- y: reward
  x: steps
  window: 20
  name: reward_dqn_ddqn_baseline
  rows:
  - ct_dqn_baseline
  - ct_ddqn_baseline
  - ct_ddqn_horizon_baseline
  title: 'Seed 002 Figs. 4-6: team reward per episode during training, baseline (mean of 20)'
- y: reward
  x: steps
  window: 20
  name: reward_nonconvex
  rows:
  - ct_ddqn_nonconvex
  - ct_ddqn_horizon_nonconvex
  - ct_msg_undirected_nonconvex
  title: Team reward per training episode on the non-convex layout (mean of 20)
claims:
- claim: DDQN learns more stably than DQN (Figs. 4-5)
  metric: team_reward
  a: '2. baseline, DDQN: 3 training seeds'
  b: '1. baseline, DQN: 3 training seeds'
  holds_if: a <= b
  stat: training_std
- claim: at test, DQN's team reward varies less than DDQN's on the baseline (the paper's surprise)
  metric: team_reward
  a: '1. baseline, DQN: 3 training seeds'
  b: '2. baseline, DDQN: 3 training seeds'
  holds_if: a <= b
  stat: std
- claim: DQN fails to learn with 2 obstacles (half of its test episodes or more fail)
  metric: failure
  a: 'check: 2 obstacles, DQN (the paper: DQN fails to learn here)'
  holds_if: a >= 0.5
- claim: DDQN fails less than DQN with 2 obstacles
  metric: failure
  a: '4. 2 obstacles, DDQN: 3 training seeds'
  b: 'check: 2 obstacles, DQN (the paper: DQN fails to learn here)'
  holds_if: a better than b
- claim: DDQN brings the object home past the V in most episodes (the paper's 2.7% failure)
  metric: failure
  a: '8. non-convex, DDQN: 4 training seeds'
  holds_if: a <= 0.5
- claim: the non-convex DDQN goes round the V rather than into its pocket
  metric: entered_v
  a: '8. non-convex, DDQN: 4 training seeds'
  holds_if: a <= 0.1
- claim: horizon learning does not help (baseline; 2 training seeds against 3)
  metric: failure
  a: '3. baseline, DDQN + horizon: 2 training seeds'
  b: '2. baseline, DDQN: 3 training seeds'
  holds_if: a not better than b
- claim: directed messages do not help (2 obstacles)
  metric: failure
  a: 6. 2 obstacles, DDQN + horizon, directed (right) messages
  b: 5. 2 obstacles, DDQN + horizon
  holds_if: a not better than b
- claim: undirected messages do not help (2 obstacles)
  metric: failure
  a: 7. 2 obstacles, DDQN + horizon, undirected (neighbour) messages
  b: 5. 2 obstacles, DDQN + horizon
  holds_if: a not better than b
- claim: directed messages do not help (non-convex)
  metric: failure
  a: 10. non-convex, DDQN + horizon, directed messages
  b: 9. non-convex, DDQN + horizon
  holds_if: a not better than b
- claim: undirected messages do not help (non-convex; 2 training seeds against 1)
  metric: failure
  a: '11. non-convex, DDQN + horizon, undirected messages: 2 training seeds'
  b: 9. non-convex, DDQN + horizon
  holds_if: a not better than b
rows:
- row: 1. baseline, DQN
  curve_label: ct_dqn_baseline, seed 0
  experiment: ct_dqn_baseline
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_1/best_model.zip
  paper:
    team_reward: -1787.7
    failure: 0.0
  paper_std:
    team_reward: 158.1
  trajectories: 0
- row: '1. baseline, DQN: training seed 1'
  curve_label: ct_dqn_baseline, seed 1
  experiment: ct_dqn_baseline
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_2/best_model.zip
  trajectories: 0
- row: '1. baseline, DQN: training seed 2'
  curve_label: ct_dqn_baseline, seed 2
  experiment: ct_dqn_baseline
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_3/best_model.zip
  trajectories: 0
- row: '1. baseline, DQN: 3 training seeds'
  experiment: ct_dqn_baseline
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_1/best_model.zip
  pool:
  - '1. baseline, DQN'
  - '1. baseline, DQN: training seed 1'
  - '1. baseline, DQN: training seed 2'
  paper:
    team_reward: -1787.7
    failure: 0.0
  paper_std:
    team_reward: 158.1
- row: 2. baseline, DDQN
  curve_label: ct_ddqn_baseline, seed 0
  experiment: ct_ddqn_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_1/best_model.zip
  paper:
    team_reward: -2219
    failure: 0.0
  paper_std:
    team_reward: 404.0
  trajectories: 0
- row: '2. baseline, DDQN: training seed 1'
  curve_label: ct_ddqn_baseline, seed 1
  experiment: ct_ddqn_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_2/best_model.zip
  trajectories: 0
- row: '2. baseline, DDQN: training seed 2'
  curve_label: ct_ddqn_baseline, seed 2
  experiment: ct_ddqn_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_3/best_model.zip
  trajectories: 0
- row: '2. baseline, DDQN: 3 training seeds'
  experiment: ct_ddqn_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_1/best_model.zip
  pool:
  - '2. baseline, DDQN'
  - '2. baseline, DDQN: training seed 1'
  - '2. baseline, DDQN: training seed 2'
  paper:
    team_reward: -2219
    failure: 0.0
  paper_std:
    team_reward: 404.0
- row: 3. baseline, DDQN + horizon
  n_episodes: 30
  experiment: ct_ddqn_horizon_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_baseline_1/best_model.zip
  paper:
    team_reward: -2162
    failure: 0.0
  paper_std:
    team_reward: 163.9
  trajectories: 0
- row: '3. baseline, DDQN + horizon: training seed 1'
  n_episodes: 30
  experiment: ct_ddqn_horizon_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_baseline_2/best_model.zip
  trajectories: 0
- row: '3. baseline, DDQN + horizon: 2 training seeds'
  experiment: ct_ddqn_horizon_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_baseline_1/best_model.zip
  pool:
  - 3. baseline, DDQN + horizon
  - '3. baseline, DDQN + horizon: training seed 1'
  paper:
    team_reward: -2162
    failure: 0.0
  paper_std:
    team_reward: 163.9
- row: 4. 2 obstacles, DDQN
  curve_label: ct_ddqn_obstacles, seed 0
  experiment: ct_ddqn_obstacles
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_obstacles_1/best_model.zip
  paper:
    team_reward: -2187.8
    failure: 0.032
  paper_std:
    team_reward: 1522.3
  trajectories: 0
- row: '4. 2 obstacles, DDQN: training seed 1'
  curve_label: ct_ddqn_obstacles, seed 1
  experiment: ct_ddqn_obstacles
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_obstacles_2/best_model.zip
  trajectories: 0
- row: '4. 2 obstacles, DDQN: training seed 2'
  curve_label: ct_ddqn_obstacles, seed 2
  experiment: ct_ddqn_obstacles
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_obstacles_3/best_model.zip
  trajectories: 0
- row: '4. 2 obstacles, DDQN: 3 training seeds'
  experiment: ct_ddqn_obstacles
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_obstacles_1/best_model.zip
  pool:
  - '4. 2 obstacles, DDQN'
  - '4. 2 obstacles, DDQN: training seed 1'
  - '4. 2 obstacles, DDQN: training seed 2'
  paper:
    team_reward: -2187.8
    failure: 0.032
  paper_std:
    team_reward: 1522.3
- row: 5. 2 obstacles, DDQN + horizon
  n_episodes: 30
  experiment: ct_ddqn_horizon_obstacles
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_obstacles_1/best_model.zip
  paper:
    team_reward: -2563.1
    failure: 0.045
  paper_std:
    team_reward: 1890.9
  trajectories: 0
- row: 6. 2 obstacles, DDQN + horizon, directed (right) messages
  n_episodes: 30
  experiment: ct_msg_directed_obstacles
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_directed_obstacles_1/best_model.zip
  paper:
    team_reward: -2496.3
    failure: 0.033
  paper_std:
    team_reward: 2665.9
  trajectories: 0
- row: 7. 2 obstacles, DDQN + horizon, undirected (neighbour) messages
  n_episodes: 30
  experiment: ct_msg_undirected_obstacles
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_undirected_obstacles_1/best_model.zip
  paper:
    team_reward: -3786.1
    failure: 0.054
  paper_std:
    team_reward: 1842.5
  trajectories: 0
- row: 8. non-convex, DDQN
  curve_label: ct_ddqn_nonconvex, seed 0
  experiment: ct_ddqn_nonconvex
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_1/best_model.zip
  paper:
    team_reward: -4472.8
    failure: 0.027
  paper_std:
    team_reward: 1180.0
- row: '8. non-convex, DDQN: training seed 1'
  curve_label: ct_ddqn_nonconvex, seed 1
  experiment: ct_ddqn_nonconvex
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_2/best_model.zip
  trajectories: 0
- row: '8. non-convex, DDQN: training seed 2'
  curve_label: ct_ddqn_nonconvex, seed 2
  experiment: ct_ddqn_nonconvex
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_3/best_model.zip
  trajectories: 0
- row: '8. non-convex, DDQN: training seed 3'
  curve_label: ct_ddqn_nonconvex, seed 3
  experiment: ct_ddqn_nonconvex
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_4/best_model.zip
  trajectories: 0
- row: '8. non-convex, DDQN: 4 training seeds'
  experiment: ct_ddqn_nonconvex
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_1/best_model.zip
  pool:
  - '8. non-convex, DDQN'
  - '8. non-convex, DDQN: training seed 1'
  - '8. non-convex, DDQN: training seed 2'
  - '8. non-convex, DDQN: training seed 3'
  paper:
    team_reward: -4472.8
    failure: 0.027
  paper_std:
    team_reward: 1180.0
- row: 9. non-convex, DDQN + horizon
  n_episodes: 30
  experiment: ct_ddqn_horizon_nonconvex
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_nonconvex_1/best_model.zip
  paper:
    team_reward: -3995.0
    failure: 0.559
  paper_std:
    team_reward: 2731.0
  trajectories: 0
- row: 10. non-convex, DDQN + horizon, directed messages
  n_episodes: 30
  experiment: ct_msg_directed_nonconvex
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_directed_nonconvex_1/best_model.zip
  paper:
    team_reward: -10233.0
    failure: 0.956
  paper_std:
    team_reward: 1587.7
  trajectories: 0
- row: 11. non-convex, DDQN + horizon, undirected messages
  n_episodes: 30
  experiment: ct_msg_undirected_nonconvex
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_undirected_nonconvex_1/best_model.zip
  paper:
    team_reward: -8856.2
    failure: 0.74
  paper_std:
    team_reward: 3795.6
  trajectories: 0
- row: '11. non-convex, DDQN + horizon, undirected messages: training seed 1'
  n_episodes: 30
  experiment: ct_msg_undirected_nonconvex
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_undirected_nonconvex_2/best_model.zip
  trajectories: 0
- row: '11. non-convex, DDQN + horizon, undirected messages: 2 training seeds'
  experiment: ct_msg_undirected_nonconvex
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_undirected_nonconvex_1/best_model.zip
  pool:
  - 11. non-convex, DDQN + horizon, undirected messages
  - '11. non-convex, DDQN + horizon, undirected messages: training seed 1'
  paper:
    team_reward: -8856.2
    failure: 0.74
  paper_std:
    team_reward: 3795.6
- row: 'check: 2 obstacles, DQN (the paper: DQN fails to learn here)'
  n_episodes: 30
  experiment: ct_dqn_obstacles
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_obstacles_1/best_model.zip
notes: 'What changed for this table (issue 15). Two defects of the env were fixed first, each with a test:
  the drive solve now warm-starts from the last tick''s impulses (before, its 20 cold Gauss-Seidel sweeps
  never reached the 25 N of ground friction when the wheels asked for 0.001 m/s, so a slow but feasible
  push moved nothing; now the rear robot at +0.001 m/s and the front one at -0.001 m/s move the object
  at 0.001 m/s), and the timeout tick pays the normal reward instead of 0. With the warm start, uniform
  random actions move the object 3.66 m in a test episode, 2.59 m of it towards the goal (make transport-diagnosis,
  5 episodes; the issue measured 0.35 m in 1500 ticks before). The DQN family''s config (zoo_configs/dqn.yml,
  ddqn.yml, message_ddqn.yml) became: 8 env copies stepped together, one gradient step of batch 256 per
  step (32 robot transitions), buffer 1e6, epsilon 1 -> 0.01 over the first 1.2M agent-steps, the target
  copied every 1000 gradient steps (the authors'' "every 1000 steps"), 8M agent-steps (about 500 training
  episodes, half the paper''s 1000; 17-20 minutes a row on this machine). The diagnosis behind the target
  interval: each copy of the target lets the Q-values grow by one factor gamma, so with copies every 1000
  gradient steps their scale grows slowly (mean Q at the start state -14 after 0.2M agent-steps, -95 after
  2M, -160 after 8M) and the early targets are nearly the immediate reward, whose direction term cos(alpha)
  is what the team can learn first; with copies every 125 gradient steps Q reached -281 by 1.2M agent-steps,
  the greedy robots all chose one action (every shared action cancels: the held-actions table of the diagnosis)
  and none of 112 training episodes arrived in 2M agent-steps (the command is in zoo_configs/dqn.yml).
  Kept from the paper: its action (+-0.001 m/s increments of a wheel speed capped at 0.1 m/s, the summary''s
  units read as cm/s), its network (64-128, RMSprop, lr 1e-4), its reward; ours: gamma 0.995 (the paper''s
  0.99997 makes the values -66,000-scale), SB3''s Huber loss. The paper tested "the best models learned
  from each" training: our learned rows test the checkpoint (saved every 200k agent-steps) with the best
  mean team reward on 10 validation episodes among the last 20 (make select-checkpoint; the episodes are
  seeded from the training seed + 10000, never a test seed); rows 1 and 2 also show seed 0''s final model.
  Rows 1, 2, 4 and 8 are trained from 3 training seeds (0, 1, 2); their pooled row gives each seed''s
  value, the mean and the range, and the claims compare the pooled rows. The other learned rows (3, 5,
  6, 7, 9, 10, 11, the DQN check with 2 obstacles,) were retrained with the same config from training
  seed 0 alone (8M agent-steps each, 17-25 minutes; the wall times of rows 6 and 7 include a 106 s pause,
  those of row 11 and the DQN check 192 s, the trainings stopped while make bench measured RLlib), and
  test their best checkpoint chosen the same way; so the claims on horizon learning and messages compare
  single training seeds, which rows 1, 2, 4 and 8 show to differ by far more than these claims'' differences
  (seed-to-seed failure 3% to 100% for DDQN on the baseline): read them as one draw each. Row 3 (horizon,
  baseline) has a second training seed (1), trained later on a machine about 4 times slower (81.6 minutes
  for the same 8M agent-steps, beside other runs), so the horizon claim compares its 2 seeds'' pooled
  row with DDQN''s 3. Row 8 (non-convex, DDQN) has a fourth training seed (3) and row 11 (undirected messages,
  non-convex) a second (1), trained together in a later session (59.3 and 67.5 minutes for 8M agent-steps
  each); the claims read row 8''s 4 seeds pooled and row 11''s 2. Evaluation: 80 seeded test episodes
  for each seed row of rows 1, 2, 4 and 8 (240 a pooled row; the paper: 1000), 30 for seed 0''s final
  models and the other paper rows, 20 for the retrained beyond rows, 10 for the earlier agents (standing
  still) and 40 for the scripted rows: with 100, 40 and 20 make reproduce-table took 937 s, over its 15
  minutes, as our learners still fail many episodes, each of which runs the full 4500 ticks (a failing
  100-episode row costs 20-30 s of one core). A failed episode is a timeout (the object not within 2 m
  of the goal after 4500 ticks); entered_v says whether the object''s centre ever entered the V''s pocket.
  The DQN rows use SB3''s DQN; the DDQN rows its subclass experiments/algos/dqn_family.py (the online
  network picks the next action, the target network values it); horizon learning samples runs of 10 consecutive
  transitions; the message rows add a second Double DQN head choosing the symbol.

  The rows beyond the paper (5-step returns, the paper''s gamma with potential shaping, the mutual-information
  message reward, PPO, the moved V, the narrow arena, the scripted potential field, seed 0''s final models)
  and their claims are in seed002_table1_beyond (make reproduce-beyond), with why row 8 fails.'
