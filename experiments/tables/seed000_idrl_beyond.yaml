table: seed000_idrl_beyond
title: 'Seed 000 beyond the slides: other learners, the future-work rows, the switch cost, shaping and
  the scripted greedy'
source: 'seed 000 (Jin et al., ICASSP 2019), slides'' table: 1000 test episodes, mean arrival rate and
  mean maximum navigation time'
metrics:
- arrival
- max_time
- collision
- arrival_collision_free
- complete
- max_time_complete
n_episodes: 500
trajectories: 3
claims:
- claim: 'Issue 16''s target, not the slides'': IDRL (switch cost, distances; 3 training seeds) reaches at least the scripted greedy''s arrival, U(1, 2) m'
  metric: arrival
  a: 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): 3 training seeds'
  b: 'U(1, 2) m: greedy nearest free target, scripted (no learning)'
  holds_if: a >= b
- claim: 'Issue 16''s target, not the slides'': IDRL (switch cost, distances; 3 training seeds) has a lower maximum navigation time than the scripted greedy, U(1, 2) m'
  metric: max_time
  a: 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): 3 training seeds'
  b: 'U(1, 2) m: greedy nearest free target, scripted (no learning)'
  holds_if: a <= b
- claim: 'Issue 16''s target, not the slides'': IDRL (switch cost, distances; 3 training seeds) reaches at least the scripted greedy''s arrival, U(3, 4) m'
  metric: arrival
  a: 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): 3 training seeds'
  b: 'U(3, 4) m: greedy nearest free target, scripted (no learning)'
  holds_if: a >= b
- claim: 'Issue 16''s target, not the slides'': IDRL (switch cost, distances; 3 training seeds) has a lower maximum navigation time than the scripted greedy, U(3, 4) m'
  metric: max_time
  a: 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): 3 training seeds'
  b: 'U(3, 4) m: greedy nearest free target, scripted (no learning)'
  holds_if: a <= b
- claim: 'Issue 16''s target: the shaped DDPG (3 training seeds) reaches the slides'' DDPG arrival, U(1, 2) m'
  metric: arrival
  a: 'U(1, 2) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  holds_if: a >= 0.82
- claim: 'Issue 16''s target: the shaped MADDPG (training seed 0) reaches the slides'' MADDPG arrival, U(1, 2) m'
  metric: arrival
  a: 'U(1, 2) m, beyond: MADDPG, steering only, the reward shaped by the distance to the nearest unreached target (issue 16)'
  holds_if: a >= 0.56
- claim: 'IDRL''s arrival rate is at least 16% above DDPG''s, U(1, 2) m, both learned: IDRL (switch cost, distances) and the shaped DDPG, 3 training seeds each'
  metric: arrival
  a: 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): 3 training seeds'
  b: 'U(1, 2) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  holds_if: a >= 1.16 * b
- claim: 'IDRL''s maximum navigation time is at least 15% below DDPG''s, U(1, 2) m, both learned: IDRL (switch cost, distances) and the shaped DDPG, 3 training seeds each'
  metric: max_time
  a: 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): 3 training seeds'
  b: 'U(1, 2) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  holds_if: a <= 0.85 * b
- claim: 'Issue 16''s target: the shaped DDPG (3 training seeds) reaches the slides'' DDPG arrival, U(3, 4) m'
  metric: arrival
  a: 'U(3, 4) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  holds_if: a >= 0.76
- claim: 'Issue 16''s target: the shaped MADDPG (training seed 0) reaches the slides'' MADDPG arrival, U(3, 4) m'
  metric: arrival
  a: 'U(3, 4) m, beyond: MADDPG, steering only, the reward shaped by the distance to the nearest unreached target (issue 16)'
  holds_if: a >= 0.49
- claim: 'IDRL''s arrival rate is at least 16% above DDPG''s, U(3, 4) m, both learned: IDRL (switch cost, distances) and the shaped DDPG, 3 training seeds each'
  metric: arrival
  a: 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): 3 training seeds'
  b: 'U(3, 4) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  holds_if: a >= 1.16 * b
- claim: 'IDRL''s maximum navigation time is at least 15% below DDPG''s, U(3, 4) m, both learned: IDRL (switch cost, distances) and the shaped DDPG, 3 training seeds each'
  metric: max_time
  a: 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): 3 training seeds'
  b: 'U(3, 4) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  holds_if: a <= 0.85 * b
- claim: 'Issue 16''s target: the shaped MADDPG with targets assigned in advance (3 training seeds) reaches the slides'' MADDPG arrival, U(1, 2) m'
  metric: arrival
  a: 'U(1, 2) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  holds_if: a >= 0.56
- claim: 'Issue 16''s target: the shaped IDRL (switch cost, distances; training seed 0) reaches the slides'' IDRL arrival, U(1, 2) m'
  metric: arrival
  a: 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances, the reward shaped by the distance to the nearest unreached target (issue 16)'
  holds_if: a >= 0.98
- claim: 'IDRL''s arrival rate is at least 16% above DDPG''s, U(1, 2) m, both shaped: IDRL (switch cost, distances; training seed 0) and the flat DDPG (3 training seeds)'
  metric: arrival
  a: 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances, the reward shaped by the distance to the nearest unreached target (issue 16)'
  b: 'U(1, 2) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  holds_if: a >= 1.16 * b
- claim: 'IDRL''s maximum navigation time is at least 15% below DDPG''s, U(1, 2) m, both shaped: IDRL (switch cost, distances; training seed 0) and the flat DDPG (3 training seeds)'
  metric: max_time
  a: 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances, the reward shaped by the distance to the nearest unreached target (issue 16)'
  b: 'U(1, 2) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  holds_if: a <= 0.85 * b
- claim: 'Issue 16''s target: the shaped MADDPG with targets assigned in advance (3 training seeds) reaches the slides'' MADDPG arrival, U(3, 4) m'
  metric: arrival
  a: 'U(3, 4) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  holds_if: a >= 0.49
- claim: 'Issue 16''s target: the shaped IDRL (switch cost, distances; training seed 0) reaches the slides'' IDRL arrival, U(3, 4) m'
  metric: arrival
  a: 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances, the reward shaped by the distance to the nearest unreached target (issue 16)'
  holds_if: a >= 0.95
- claim: 'IDRL''s arrival rate is at least 16% above DDPG''s, U(3, 4) m, both shaped: IDRL (switch cost, distances; training seed 0) and the flat DDPG (3 training seeds)'
  metric: arrival
  a: 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances, the reward shaped by the distance to the nearest unreached target (issue 16)'
  b: 'U(3, 4) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  holds_if: a >= 1.16 * b
- claim: 'IDRL''s maximum navigation time is at least 15% below DDPG''s, U(3, 4) m, both shaped: IDRL (switch cost, distances; training seed 0) and the flat DDPG (3 training seeds)'
  metric: max_time
  a: 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances, the reward shaped by the distance to the nearest unreached target (issue 16)'
  b: 'U(3, 4) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  holds_if: a <= 0.85 * b
rows:
- row: 'U(1, 2) m: greedy nearest free target, scripted (no learning)'
  experiment: greedy_small
  algo: greedy_targets
  agent: results/trained_agents/greedy_targets/greedy_small_1/greedy_small.zip
  trajectories: 0
- row: 'U(3, 4) m: greedy nearest free target, scripted (no learning)'
  experiment: greedy_large
  algo: greedy_targets
  agent: results/trained_agents/greedy_targets/greedy_large_1/greedy_large.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: TD3, targets assigned at random'
  experiment: idrl_td3_small
  algo: td3
  agent: results/trained_agents/td3/idrl_td3_small_1/idrl_td3_small.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: PPO, targets assigned at random'
  experiment: idrl_ppo_small
  algo: ppo
  agent: results/trained_agents/ppo/idrl_ppo_small_1/idrl_ppo_small.zip
  trajectories: 0
- row: 'U(1, 2) m, future work: IDRL with 5 robots and 5 targets (retrained)'
  experiment: idrl_small_5
  algo: idrl
  agent: results/trained_agents/idrl/idrl_small_5_2/idrl_small_5.zip
  trajectories: 0
- row: 'U(1, 2) m, future work: greedy nearest free target, 5 robots and 5 targets, scripted'
  experiment: greedy_small_5
  algo: greedy_targets
  agent: results/trained_agents/greedy_targets/greedy_small_5_1/greedy_small_5.zip
  trajectories: 0
- row: 'U(1, 2) m, future work: IDRL, robots announcing their targets'
  experiment: idrl_small_shared
  algo: idrl
  agent: results/trained_agents/idrl/idrl_small_shared_2/idrl_small_shared.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: IDRL with a cost of 1 for changing its announced target (issue 16)'
  experiment: idrl_small_switch
  algo: idrl
  agent: results/trained_agents/idrl/idrl_small_switch_1/idrl_small_switch.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: IDRL with the switch cost, a robot''s episode ending at its target (issue 16)'
  experiment: idrl_small_switch_robot
  algo: idrl
  agent: results/trained_agents/idrl/idrl_small_switch_robot_1/idrl_small_switch_robot.zip
  trajectories: 0
- row: 'U(3, 4) m, beyond: IDRL with a cost of 1 for changing its announced target (issue 16)'
  experiment: idrl_large_switch
  algo: idrl
  agent: results/trained_agents/idrl/idrl_large_switch_1/idrl_large_switch.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16)'
  experiment: idrl_small_switch_dist
  algo: idrl
  agent: results/trained_agents/idrl/idrl_small_switch_dist_1/idrl_small_switch_dist.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): training seed 1'
  experiment: idrl_small_switch_dist
  algo: idrl
  agent: results/trained_agents/idrl/idrl_small_switch_dist_2/idrl_small_switch_dist.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): training seed 2'
  experiment: idrl_small_switch_dist
  algo: idrl
  agent: results/trained_agents/idrl/idrl_small_switch_dist_3/idrl_small_switch_dist.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): 3 training seeds'
  experiment: idrl_small_switch_dist
  algo: idrl
  agent: results/trained_agents/idrl/idrl_small_switch_dist_1/idrl_small_switch_dist.zip
  trajectories: 0
  pool:
  - 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16)'
  - 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): training seed 1'
  - 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): training seed 2'
- row: 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16)'
  experiment: idrl_large_switch_dist
  algo: idrl
  agent: results/trained_agents/idrl/idrl_large_switch_dist_1/idrl_large_switch_dist.zip
  trajectories: 0
- row: 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): training seed 1'
  experiment: idrl_large_switch_dist
  algo: idrl
  agent: results/trained_agents/idrl/idrl_large_switch_dist_2/idrl_large_switch_dist.zip
  trajectories: 0
- row: 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): training seed 2'
  experiment: idrl_large_switch_dist
  algo: idrl
  agent: results/trained_agents/idrl/idrl_large_switch_dist_3/idrl_large_switch_dist.zip
  trajectories: 0
- row: 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): 3 training seeds'
  experiment: idrl_large_switch_dist
  algo: idrl
  agent: results/trained_agents/idrl/idrl_large_switch_dist_1/idrl_large_switch_dist.zip
  trajectories: 0
  pool:
  - 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16)'
  - 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): training seed 1'
  - 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances (issue 16): training seed 2'
- row: 'U(1, 2) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16)'
  curve_label: 'idrl_ddpg_small_shaped, seed 0'
  experiment: idrl_ddpg_small_shaped
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_small_shaped_1/idrl_ddpg_small_shaped.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 1'
  curve_label: 'idrl_ddpg_small_shaped, seed 1'
  experiment: idrl_ddpg_small_shaped
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_small_shaped_2/idrl_ddpg_small_shaped.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 2'
  curve_label: 'idrl_ddpg_small_shaped, seed 2'
  experiment: idrl_ddpg_small_shaped
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_small_shaped_3/idrl_ddpg_small_shaped.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  experiment: idrl_ddpg_small_shaped
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_small_shaped_1/idrl_ddpg_small_shaped.zip
  trajectories: 0
  pool:
  - 'U(1, 2) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16)'
  - 'U(1, 2) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 1'
  - 'U(1, 2) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 2'
  paper:
    arrival: 0.82
    max_time: 48.62
- row: 'U(1, 2) m, beyond: MADDPG, steering only, the reward shaped by the distance to the nearest unreached target (issue 16)'
  curve_label: 'maddpg_small_shaped, seed 0'
  experiment: maddpg_small_shaped
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_small_shaped_1/maddpg_small_shaped.zip
  trajectories: 0
  paper:
    arrival: 0.56
    max_time: 50.72
- row: 'U(3, 4) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16)'
  curve_label: 'idrl_ddpg_large_shaped, seed 0'
  experiment: idrl_ddpg_large_shaped
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_large_shaped_1/idrl_ddpg_large_shaped.zip
  trajectories: 0
- row: 'U(3, 4) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 1'
  curve_label: 'idrl_ddpg_large_shaped, seed 1'
  experiment: idrl_ddpg_large_shaped
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_large_shaped_2/idrl_ddpg_large_shaped.zip
  trajectories: 0
- row: 'U(3, 4) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 2'
  curve_label: 'idrl_ddpg_large_shaped, seed 2'
  experiment: idrl_ddpg_large_shaped
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_large_shaped_3/idrl_ddpg_large_shaped.zip
  trajectories: 0
- row: 'U(3, 4) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  experiment: idrl_ddpg_large_shaped
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_large_shaped_1/idrl_ddpg_large_shaped.zip
  trajectories: 0
  pool:
  - 'U(3, 4) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16)'
  - 'U(3, 4) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 1'
  - 'U(3, 4) m, beyond: DDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 2'
  paper:
    arrival: 0.76
    max_time: 49.05
- row: 'U(3, 4) m, beyond: MADDPG, steering only, the reward shaped by the distance to the nearest unreached target (issue 16)'
  curve_label: 'maddpg_large_shaped, seed 0'
  experiment: maddpg_large_shaped
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_large_shaped_1/maddpg_large_shaped.zip
  trajectories: 0
  paper:
    arrival: 0.49
    max_time: 50.99
- row: 'U(1, 2) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16)'
  curve_label: 'maddpg_small_shaped_assigned, seed 0'
  experiment: maddpg_small_shaped_assigned
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_small_shaped_assigned_1/maddpg_small_shaped_assigned.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 1'
  curve_label: 'maddpg_small_shaped_assigned, seed 1'
  experiment: maddpg_small_shaped_assigned
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_small_shaped_assigned_2/maddpg_small_shaped_assigned.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 2'
  curve_label: 'maddpg_small_shaped_assigned, seed 2'
  experiment: maddpg_small_shaped_assigned
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_small_shaped_assigned_3/maddpg_small_shaped_assigned.zip
  trajectories: 0
- row: 'U(1, 2) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  experiment: maddpg_small_shaped_assigned
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_small_shaped_assigned_1/maddpg_small_shaped_assigned.zip
  trajectories: 0
  pool:
  - 'U(1, 2) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16)'
  - 'U(1, 2) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 1'
  - 'U(1, 2) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 2'
  paper:
    arrival: 0.56
    max_time: 50.72
- row: 'U(1, 2) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances, the reward shaped by the distance to the nearest unreached target (issue 16)'
  curve_label: 'idrl_small_switch_dist_shaped, seed 0'
  experiment: idrl_small_switch_dist_shaped
  algo: idrl
  agent: results/trained_agents/idrl/idrl_small_switch_dist_shaped_1/idrl_small_switch_dist_shaped.zip
  trajectories: 0
  paper:
    arrival: 0.98
    max_time: 41.34
- row: 'U(3, 4) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16)'
  curve_label: 'maddpg_large_shaped_assigned, seed 0'
  experiment: maddpg_large_shaped_assigned
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_large_shaped_assigned_1/maddpg_large_shaped_assigned.zip
  trajectories: 0
- row: 'U(3, 4) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 1'
  curve_label: 'maddpg_large_shaped_assigned, seed 1'
  experiment: maddpg_large_shaped_assigned
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_large_shaped_assigned_2/maddpg_large_shaped_assigned.zip
  trajectories: 0
- row: 'U(3, 4) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 2'
  curve_label: 'maddpg_large_shaped_assigned, seed 2'
  experiment: maddpg_large_shaped_assigned
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_large_shaped_assigned_3/maddpg_large_shaped_assigned.zip
  trajectories: 0
- row: 'U(3, 4) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): 3 training seeds'
  experiment: maddpg_large_shaped_assigned
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_large_shaped_assigned_1/maddpg_large_shaped_assigned.zip
  trajectories: 0
  pool:
  - 'U(3, 4) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16)'
  - 'U(3, 4) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 1'
  - 'U(3, 4) m, beyond: MADDPG, targets assigned at random, the reward shaped by the distance to the target (issue 16): training seed 2'
  paper:
    arrival: 0.49
    max_time: 50.99
- row: 'U(3, 4) m, beyond: IDRL with the switch cost, Q_ts given each target''s distances, the reward shaped by the distance to the nearest unreached target (issue 16)'
  curve_label: 'idrl_large_switch_dist_shaped, seed 0'
  experiment: idrl_large_switch_dist_shaped
  algo: idrl
  agent: results/trained_agents/idrl/idrl_large_switch_dist_shaped_1/idrl_large_switch_dist_shaped.zip
  trajectories: 0
  paper:
    arrival: 0.95
    max_time: 41.86
notes: 'Rows beyond the slides. The slides'' rows, the env''s constants, the two readings of the slides''
  DDPG and the test episodes (500 a row) are in seed000_idrl (make reproduce-table); the rows below use
  the same env and seeds.

  arrival_collision_free is the arrival of an episode with no collision, 0 for one with any: the scripted
  greedy, which ignores obstacles and the other robots, falls from 0.916 / 0.869 to 0.370 / 0.232 there,
  below IDRL''s 0.460 / 0.300 (seed000_idrl).

  The slides'' two future-work rows train like the core IDRL rows (1.5M agent-steps, zoo_configs/idrl.yml):
  5 robots and 5 targets (idrl_small_5; the target-selection network has one output per target, so the
  3-target policy cannot be reused and this one is retrained), and robots announcing their chosen target
  (idrl_small_shared: the action gets a second part, the announced target, and every robot''s state holds
  the others'' last announcements; IDRL announces the target its Q network picked). Compare the 5-robot
  row with the 3-robot IDRL row for scale only: its episodes have more targets to reach in the same 60
  s. The TD3 row trained 0.5M agent-steps, a third of the others'' budget, to fit an earlier session.
  IDRL''s target choice flickered (issue 16: 243 changes of target in the first test episode, most of
  them A-B-A reversals between near-equal Q values). The row ''IDRL with a cost of 1 for changing its
  announced target'' (idrl_small_switch, beyond the slides: the env''s switch_cost, paid when a robot
  changes its announced target while the old one is unreached, with its own last announcement in its state
  so that the stateless Q_ts can keep a choice; training seed 0, 1.5M agent-steps, 3717 s beside four
  other trainings) changes target 50.7 times an episode against 212.7 (41.5 and 187.5 of them A-B-A reversals)
  over the first 50 test episodes, and the first test episode''s 243 changes fall to 29 (results/tables/seed000_idrl_switching.md
  and results/figures/seed000_idrl_switching.png, make reproduce-beyond via python -m experiments.analysis.idrl_switching).
  One training seed: no claim compares it with IDRL yet. The same on U(3, 4) m (idrl_large_switch, training
  seed 0, 4012 s beside three other trainings) is the last row. Where IDRL loses its time to the scripted
  greedy (results/tables/seed000_idrl_factors.md, python -m experiments.analysis.idrl_factors, run by
  make reproduce-beyond: the two switch-cost agents'' halves crossed with the greedy''s on 100 test episodes
  each): with IDRL''s steering, the nearest free target reaches 0.927 / 0.923 of the targets with a max
  time of 24.5 / 26.7 s (U(1, 2) / U(3, 4) m), Q_ts''s choice 0.957 / 0.877 in 28.6 / 35.5 s; with straight
  steering, 0.910 / 0.897 (the greedy) and 0.900 / 0.750. So the avoidance actor mu adds arrival on both
  sizes, and the learned target choice costs 4-9 s of the maximum time (and, on U(3, 4) m, arrival): Q_ts
  picks the nearest free target in only 56% / 47% of the robot-steps with two or more free, and the rest
  buys no time. IDRL beating the greedy on both arrival and time needs a better target choice, not better
  avoidance. The switch-cost agent under the per-robot reading (idrl_small_switch_robot: episode_end robot,
  one change; training seed 0, 5712 s beside two to four other trainings) reaches fewer targets (0.855
  against 0.942) later (37.1 s against 30.1 s) and collides less (28.2% of its episodes against 52.2%,
  collision-free arrival 0.671 against 0.477): with a robot''s own time cost ending at its target, Q_ts
  is paid for a target reached before the others, and a robot parked at its target is an obstacle to the
  others; so for IDRL as for the flat DDPG, the per-robot reading is not the one under which the slides''
  numbers are reached, and the team reading stays the default. The rows ''Q_ts given each target''s distances''
  (idrl_small_switch_dist, idrl_large_switch_dist: the switch-cost agents with one change, IDRLPolicy
  ts_features=distances: beside the state, Q_ts sees per target the robot''s own distance and the nearest
  other robot''s, rotation-invariant, in 10 m units, where the state reads a target 1 m away as 0.024
  in the robot frame; 1.5M agent-steps, training seeds 0, 1, 2, 2463-2576 s each, two at a time) reach
  more targets than the scripted greedy on every training seed and size: 0.947 / 0.952 / 0.957 (pooled
  0.952) against 0.916 on U(1, 2) m, 0.922 / 0.899 / 0.915 (pooled 0.912) against 0.869 on U(3, 4) m.
  Their max time is below the greedy''s only pooled (26.0 s against 26.5 s; 29.5 s against 30.4 s), not
  on every seed (27.9 / 25.8 / 24.3 s; 28.2 / 30.6 / 29.7 s), so "a lower time than the greedy" does not
  hold across training seeds yet; the four claims marked "issue 16''s target, not the slides''" compare
  the pooled rows. The slides'' 0.98 / 0.95 stay out of reach. In the factors analysis the learned choice
  of these agents adds arrival over the nearest free target with the same steering (0.943 against 0.920,
  0.947 against 0.930) but still costs time (28.0 s against 24.4 s, 27.7 s against 26.5 s), and it still
  picks the nearest free target in only 55-56% of the robot-steps with a choice. On the steps with two
  or more robots driving and two or more targets unreached, two robots head for the same target in 0.893
  of them, against 0.861 had each taken its nearest unreached target on the same steps (results/tables/seed000_idrl_switching.md,
  50 test episodes, U(1, 2) m; the switch cost alone: 0.928 against 0.881): Q_ts has not learned to split
  the targets between the robots, our reading being credit assignment: every robot is paid the team''s
  -1 a step, so a choice that duplicates another robot''s costs the chooser nothing of its own (the next
  try, c_target in zoo_configs/idrl.yml, pays the robot that reaches a target first).

  The shaped rows (issue 16, beyond the slides): the env''s potential-based shaping adds gamma Phi(s'')
  - Phi(s) to each robot''s reward, Phi being minus its distance to its target (the assigned one, else
  the nearest unreached) in steps at 1 m/s, learned at gamma 0.99; it leaves the slides'' optimal policies
  unchanged (Ng et al. 1999), so the env''s default stays the slides'' reward and every shaped row names
  it in its experiment. The flat DDPG (idrl_ddpg_*_shaped, 0.6M agent-steps, 0.4x the unshaped rows''
  budget, 586-620 s each two at a time) learns on every training seed: arrival 0.997 / 0.987 / 0.989 (pooled
  0.991; slides 0.82) on U(1, 2) m, 0.926 / 0.855 / 0.922 (pooled 0.901; slides 0.76) on U(3, 4) m, with
  collisions in 8.5% of the episodes pooled on either size (the distance IDRL: 50.1% / 64.2% pooled).
  MADDPG shaped towards the nearest unreached target (maddpg_*_shaped, steering only as the slides'')
  reaches 0.201 / 0.359: every robot is pulled to its nearest target, often the same one; with one change,
  targets assigned in advance as the flat DDPG''s are (maddpg_*_shaped_assigned, 0.6M agent-steps), training
  seeds 0 / 1 / 2 reach 0.733 / 0.749 / 0.837 (pooled 0.773; slides 0.56) on U(1, 2) m and 0.549 / 0.787
  / 0.673 (pooled 0.670; slides 0.49) on U(3, 4) m: every seed above the slides'' MADDPG, with collisions
  in 24.8% / 11.6% / 9.8% of the episodes (U(1, 2) m) and 18.2% / 23.6% / 26.4% (U(3, 4) m); seeds 1 and
  2 took 805-854 s each, two at a time. IDRL with the same shaping (idrl_*_switch_dist_shaped, seed 0,
  1.5M) reaches 0.951 / 0.813, no more than unshaped (0.952 / 0.912 pooled), below the slides'' 0.98 /
  0.95. So against a DDPG that learned, the slides'' claims do not hold here: IDRL''s arrival is 0.96x
  / 1.01x the shaped DDPG''s (the slides: at least 1.16x) and its time 0.92x / 0.76x (at most 0.85x: holds
  on U(3, 4) m only), the unshaped IDRL against the shaped DDPG, 3 training seeds each; the shaped IDRL
  of seed 0 does no better. Our reading: with straight steering as a prior and a learned avoidance, IDRL''s
  structure gives the arrival a flat learner earns from a dense signal, and IDRL collides in half its
  episodes or more where the shaped DDPG rarely does.'
part: beyond
