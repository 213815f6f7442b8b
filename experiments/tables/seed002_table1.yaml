table: seed002_table1
title: 'Seed 002 Table I: four robots gripping an object, baseline / obstacles / non-convex V'
source: 'seed 002, Table I (1000 test episodes a row): average team reward, its standard deviation and the share
  of failed episodes'
metrics:
- team_reward
- failure
- success
- ticks
n_episodes: 200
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
  - ct_msg_bonus_nonconvex
  - ct_ppo_nonconvex
  title: Team reward per training episode on the non-convex layout (mean of 20)
rows:
- row: 1. baseline, DQN
  experiment: ct_dqn_baseline
  algo: dqn
  agent: results/trained_agents/dqn/ct_dqn_baseline_1/ct_dqn_baseline.zip
  paper:
    team_reward: -1787.7
    failure: 0.0
  paper_std:
    team_reward: 158.1
  trajectories: 0
- row: 2. baseline, DDQN
  experiment: ct_ddqn_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_1/ct_ddqn_baseline.zip
  paper:
    team_reward: -2219
    failure: 0.0
  paper_std:
    team_reward: 404.0
  trajectories: 0
- row: 3. baseline, DDQN + horizon
  experiment: ct_ddqn_horizon_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_baseline_1/ct_ddqn_horizon_baseline.zip
  paper:
    team_reward: -2162
    failure: 0.0
  paper_std:
    team_reward: 163.9
  trajectories: 0
- row: 4. 2 obstacles, DDQN
  experiment: ct_ddqn_obstacles
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_obstacles_1/ct_ddqn_obstacles.zip
  paper:
    team_reward: -2187.8
    failure: 0.032
  paper_std:
    team_reward: 1522.3
  trajectories: 0
- row: 5. 2 obstacles, DDQN + horizon
  experiment: ct_ddqn_horizon_obstacles
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_obstacles_1/ct_ddqn_horizon_obstacles.zip
  paper:
    team_reward: -2563.1
    failure: 0.045
  paper_std:
    team_reward: 1890.9
  trajectories: 0
- row: 6. 2 obstacles, DDQN + horizon, directed (right) messages
  experiment: ct_msg_directed_obstacles
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_directed_obstacles_1/ct_msg_directed_obstacles.zip
  paper:
    team_reward: -2496.3
    failure: 0.033
  paper_std:
    team_reward: 2665.9
  trajectories: 0
- row: 7. 2 obstacles, DDQN + horizon, undirected (neighbour) messages
  experiment: ct_msg_undirected_obstacles
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_undirected_obstacles_1/ct_msg_undirected_obstacles.zip
  paper:
    team_reward: -3786.1
    failure: 0.054
  paper_std:
    team_reward: 1842.5
  trajectories: 0
- row: 8. non-convex, DDQN
  experiment: ct_ddqn_nonconvex
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_1/ct_ddqn_nonconvex.zip
  paper:
    team_reward: -4472.8
    failure: 0.027
  paper_std:
    team_reward: 1180.0
- row: 9. non-convex, DDQN + horizon
  experiment: ct_ddqn_horizon_nonconvex
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_horizon_nonconvex_1/ct_ddqn_horizon_nonconvex.zip
  paper:
    team_reward: -3995.0
    failure: 0.559
  paper_std:
    team_reward: 2731.0
  trajectories: 0
- row: 10. non-convex, DDQN + horizon, directed messages
  experiment: ct_msg_directed_nonconvex
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_directed_nonconvex_1/ct_msg_directed_nonconvex.zip
  paper:
    team_reward: -10233.0
    failure: 0.956
  paper_std:
    team_reward: 1587.7
  trajectories: 0
- row: 11. non-convex, DDQN + horizon, undirected messages
  experiment: ct_msg_undirected_nonconvex
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_undirected_nonconvex_1/ct_msg_undirected_nonconvex.zip
  paper:
    team_reward: -8856.2
    failure: 0.74
  paper_std:
    team_reward: 3795.6
  trajectories: 0
- row: 'beyond: 2 obstacles, DDQN with SB3''s 5-step returns'
  experiment: ct_ddqn_nstep_obstacles
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nstep_obstacles_1/ct_ddqn_nstep_obstacles.zip
  trajectories: 0
- row: 'beyond: non-convex, undirected messages + mutual-information message reward'
  experiment: ct_msg_bonus_nonconvex
  algo: message_ddqn
  agent: results/trained_agents/message_ddqn/ct_msg_bonus_nonconvex_1/ct_msg_bonus_nonconvex.zip
  trajectories: 0
- row: 'beyond: non-convex, PPO'
  experiment: ct_ppo_nonconvex
  algo: ppo
  agent: results/trained_agents/ppo/ct_ppo_nonconvex_1/ct_ppo_nonconvex.zip
- row: 'beyond: V moved onto the start-goal line each episode, DDQN'
  experiment: ct_ddqn_nonconvex_random
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_random_1/ct_ddqn_nonconvex_random.zip
- row: 'beyond: non-convex in a narrow arena (5 m), DDQN'
  experiment: ct_ddqn_nonconvex_narrow
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_narrow_1/ct_ddqn_nonconvex_narrow.zip
  trajectories: 0
- row: 'beyond: 2 obstacles, scripted potential field (no learning)'
  experiment: ct_field_obstacles
  algo: transport_field
  agent: results/trained_agents/transport_field/ct_field_obstacles_1/ct_field_obstacles.zip
  trajectories: 0
- row: 'beyond: non-convex, scripted potential field (no learning)'
  experiment: ct_field_nonconvex
  algo: transport_field
  agent: results/trained_agents/transport_field/ct_field_nonconvex_1/ct_field_nonconvex.zip
