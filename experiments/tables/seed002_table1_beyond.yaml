table: seed002_table1_beyond
title: 'Seed 002 beyond Table I: other learners, shaping, a message reward, other maps and the scripted
  field'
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
  name: reward_nonconvex
  rows:
  - ct_ddqn_nonconvex
  - ct_msg_undirected_nonconvex
  - ct_msg_bonus_nonconvex
  - ct_ppo_nonconvex
  title: Team reward per training episode on the non-convex layout (mean of 20)
- y: team_reward
  x: steps
  window: 20
  name: team_reward_nonconvex_shaped
  rows:
  - ct_ddqn_nonconvex
  - ct_ddqn_nonconvex_shaped
  title: 'Non-convex: the paper''s team reward per training episode, row 8 and the shaped row (mean of 20)'
claims:
- claim: 'beyond (the seed''s future work): a mutual-information message reward makes messages help (non-convex)'
  metric: failure
  a: 'beyond: non-convex, undirected messages + mutual-information message reward'
  b: '11. non-convex, DDQN + horizon, undirected messages: 2 training seeds'
  holds_if: a better than b
- claim: 'beyond: with the paper''s gamma and potential shaping, DDQN brings the object past the V in most episodes'
  metric: failure
  a: 'beyond: non-convex, DDQN with the paper''s gamma and potential shaping: 3 training seeds'
  holds_if: a <= 0.5
- claim: 'beyond: shaping with the paper''s gamma fails less than the paper''s recipe (row 8, non-convex)'
  metric: failure
  a: 'beyond: non-convex, DDQN with the paper''s gamma and potential shaping: 3 training seeds'
  b: '8. non-convex, DDQN: 4 training seeds'
  holds_if: a better than b
- claim: 'the non-convex DDQN goes round the V rather than into its pocket (the shaped agents, which pass it)'
  metric: entered_v
  a: 'beyond: non-convex, DDQN with the paper''s gamma and potential shaping: 3 training seeds'
  holds_if: a <= 0.1
rows:
- row: '1. baseline, DQN: training seed 0, the final model (not the best checkpoint)'
  n_episodes: 30
  experiment: ct_dqn_baseline
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_1/ct_dqn_baseline.zip
  trajectories: 0
- row: '2. baseline, DDQN: training seed 0, the final model (not the best checkpoint)'
  n_episodes: 30
  experiment: ct_ddqn_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_1/ct_ddqn_baseline.zip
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
  trajectories: 0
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
- row: 'beyond: 2 obstacles, DDQN with SB3''s 5-step returns'
  n_episodes: 20
  experiment: ct_ddqn_nstep_obstacles
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nstep_obstacles_1/best_model.zip
  trajectories: 0
- row: 'beyond: non-convex, DDQN with the paper''s gamma and potential shaping'
  curve_label: ct_ddqn_nonconvex_shaped, seed 0
  experiment: ct_ddqn_nonconvex_shaped
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_shaped_1/best_model.zip
- row: 'beyond: non-convex, DDQN with the paper''s gamma and potential shaping: training seed 1'
  curve_label: ct_ddqn_nonconvex_shaped, seed 1
  experiment: ct_ddqn_nonconvex_shaped
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_shaped_2/best_model.zip
  trajectories: 0
- row: 'beyond: non-convex, DDQN with the paper''s gamma and potential shaping: training seed 2'
  curve_label: ct_ddqn_nonconvex_shaped, seed 2
  experiment: ct_ddqn_nonconvex_shaped
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_shaped_3/best_model.zip
  trajectories: 0
- row: 'beyond: non-convex, DDQN with the paper''s gamma and potential shaping: 3 training seeds'
  experiment: ct_ddqn_nonconvex_shaped
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_shaped_1/best_model.zip
  pool:
  - 'beyond: non-convex, DDQN with the paper''s gamma and potential shaping'
  - 'beyond: non-convex, DDQN with the paper''s gamma and potential shaping: training seed 1'
  - 'beyond: non-convex, DDQN with the paper''s gamma and potential shaping: training seed 2'
- row: 'beyond: baseline, DDQN with the paper''s gamma and potential shaping'
  experiment: ct_ddqn_baseline_shaped
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_shaped_1/best_model.zip
  trajectories: 0
- row: 'beyond: non-convex, undirected messages + mutual-information message reward'
  n_episodes: 20
  experiment: ct_msg_bonus_nonconvex
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_bonus_nonconvex_1/best_model.zip
  trajectories: 0
- row: 'beyond: non-convex, PPO'
  n_episodes: 10
  experiment: ct_ppo_nonconvex
  algo: ppo
  agent: results/trained_agents/ppo/ct_ppo_nonconvex_1/ct_ppo_nonconvex.zip
- row: 'beyond: V moved onto the start-goal line each episode, DDQN'
  n_episodes: 10
  experiment: ct_ddqn_nonconvex_random
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_random_1/ct_ddqn_nonconvex_random.zip
- row: 'beyond: non-convex in a narrow arena (5 m), DDQN'
  n_episodes: 10
  experiment: ct_ddqn_nonconvex_narrow
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_narrow_1/ct_ddqn_nonconvex_narrow.zip
  trajectories: 0
- row: 'beyond: 2 obstacles, scripted potential field (no learning)'
  experiment: ct_field_obstacles
  algo: transport_field
  agent: results/trained_agents/transport_field/ct_field_obstacles_1/ct_field_obstacles.zip
  n_episodes: 40
  trajectories: 0
- row: 'beyond: non-convex, scripted potential field (no learning)'
  experiment: ct_field_nonconvex
  algo: transport_field
  agent: results/trained_agents/transport_field/ct_field_nonconvex_1/ct_field_nonconvex.zip
  n_episodes: 40
notes: 'Rows beyond the paper''s Table I. The paper''s rows, the env''s fixes, the DQN family''s config,
  the checkpoint choice and the test episodes are in seed002_table1 (make reproduce-table); rows 8 and
  11 are repeated here because the claims below compare against them. The beyond rows with 5-step returns
  and with the message reward were retrained with Table I''s config from training seed 0 alone (8M agent-steps
  each) and test their best checkpoint chosen as Table I''s rows do; the beyond rows PPO, V on the start-goal
  line and narrow arena were not retrained (no time left in the session): their agents are the earlier
  ones (0.5M agent-steps, the old physics and config), which never moved the object. Rows 1 and 2 also
  show seed 0''s final model (not the best checkpoint). The mutual-information row pays the sender the
  pointwise mutual information between its symbol and the receiver''s next motion action. The scripted
  potential-field rows show what the physics allows.

  Why row 8 fails, and rows that pass the V (beyond the paper, a later session). Row 8''s agents fail
  by a slow drift, not at the V: in greedy test episodes of seed 3 the object moves towards the goal at
  0.010-0.013 m/s (v_max 0.1) and ends in front of the V, 7.4 to 8.2 m from the goal. That is what the
  paper''s reward asks for at gamma 0.995: any motion towards the goal pays -1 a tick whatever its speed,
  so speed buys only the episode''s end, at least 1500 ticks away, worth gamma^T / (1 - gamma) = 0.1 against
  the -200 of drifting for ever, and a detour round the V (ticks at -2) never pays; with the target copied
  every 1000 gradient steps the learned values see about 250 ticks (mean Q -160 at the start state after
  8M agent-steps). Two tries at a longer horizon, from training seed 0, did not learn: gamma 0.999 alone
  (2M agent-steps on the baseline, 11.8 minutes: the second half of its training episodes averaged -6928
  with 16% arriving, against -7481 and 10% at 0.995 over the same steps, but its final greedy policy held
  the object still), and actions held 10 ticks with gamma 0.9997 a tick and the target copied every 500
  gradient steps (zoo_configs/ddqn.yml, ct_ddqn_*_hold10, stopped after 1.9M and 2.3M decisions: no training
  episode arrived; Q at the start state -1325 with its 9 actions within 0.56, the values'' common growth
  swamping the actions'' differences). The rows ''with the paper''s gamma and potential shaping'' take
  the values'' scale out: the paper''s gamma 0.99997 and, in the learner''s reward only, F = gamma Phi(s'')
  - Phi(s) (Ng, Harada and Russell 1999), Phi minus the object''s path to the goal round the V in ticks
  at v_max (the env''s shaping; with the learner''s own gamma the shaped task has the paper''s optimal
  policies); the table reports the paper''s team reward. 4M agent-steps (half of row 8''s), epsilon over
  the first 1.2M as in row 8, the rest row 8''s config; the non-convex row from 3 training seeds (32.3,
  33.9 and 33.3 minutes, trained two or three at a time), the baseline one from seed 0 with 2M agent-steps
  (epsilon over 0.6M; 13.5 minutes); each tests its best checkpoint chosen as the other rows'' are (best
  at 2.8M, 1.2M and 3.4M; baseline 1.4M).'
part: beyond
