table: seed000_idrl
title: 'Seed 000: cooperative navigation to scattered targets, arrival rate and maximum navigation time'
source: 'seed 000 (Jin et al., ICASSP 2019), slides'' table: 1000 test episodes, mean arrival rate and mean maximum
  navigation time'
metrics:
- arrival
- max_time
- collision
- complete
- max_time_complete
trajectories: 3
curves:
- y: reward
  x: steps
  window: 50
  name: convergence_small
  rows:
  - idrl_small
  - idrl_ddpg_small
  - maddpg_small
  title: 'Seed 000 convergence curves, U(1, 2) m: episode reward of a robot (mean of 50)'
rows:
- row: 'U(1, 2) m: IDRL'
  experiment: idrl_small
  algo: idrl
  agent: results/trained_agents/idrl/idrl_small_1/idrl_small.zip
  paper:
    arrival: 0.98
    max_time: 41.34
- row: 'U(1, 2) m: DDPG, targets assigned at random'
  experiment: idrl_ddpg_small
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_small_1/idrl_ddpg_small.zip
  paper:
    arrival: 0.82
    max_time: 48.62
- row: 'U(1, 2) m: MADDPG, steering only'
  experiment: maddpg_small
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_small_1/maddpg_small.zip
  paper:
    arrival: 0.56
    max_time: 50.72
  trajectories: 0
- row: 'U(1, 2) m: greedy nearest free target, scripted (no learning)'
  experiment: greedy_small
  algo: greedy_targets
  agent: results/trained_agents/greedy_targets/greedy_small_1/greedy_small.zip
  trajectories: 0
- row: 'U(3, 4) m: IDRL'
  experiment: idrl_large
  algo: idrl
  agent: results/trained_agents/idrl/idrl_large_1/idrl_large.zip
  paper:
    arrival: 0.95
    max_time: 41.86
- row: 'U(3, 4) m: DDPG, targets assigned at random'
  experiment: idrl_ddpg_large
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_large_1/idrl_ddpg_large.zip
  paper:
    arrival: 0.76
    max_time: 49.05
- row: 'U(3, 4) m: MADDPG, steering only'
  experiment: maddpg_large
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_large_1/maddpg_large.zip
  paper:
    arrival: 0.49
    max_time: 50.99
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
  agent: results/trained_agents/idrl/idrl_small_5_1/idrl_small_5.zip
  trajectories: 0
- row: 'U(1, 2) m, future work: IDRL, robots announcing their targets'
  experiment: idrl_small_shared
  algo: idrl
  agent: results/trained_agents/idrl/idrl_small_shared_1/idrl_small_shared.zip
  trajectories: 0
notes: 'max_time is the time the last target was reached, and the 60 s limit in episodes

  that did not reach every target (as the slides'' mean maximum navigation time must have counted

  them; max_time_complete averages only the completed episodes). Every constant of the env is

  ours (the slides publish none): a 30 x 30 m arena, 3 robots at 1 m/s, 10 obstacles; see the

  parameters below. Our times are therefore not on the slides'' scale: compare the rows'' ratios.'
