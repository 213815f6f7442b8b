table: seed000_idrl
title: 'Seed 000: cooperative navigation to scattered targets, arrival rate and maximum navigation time'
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
- y: reward
  x: steps
  window: 50
  name: convergence_large
  rows:
  - idrl_large
  - idrl_ddpg_large
  - maddpg_large
  title: 'Seed 000 convergence curves, U(3, 4) m: episode reward of a robot (mean of 50)'
claims:
- claim: IDRL's arrival rate is at least 16% above DDPG's, U(1, 2) m (DDPG from 3 training seeds, IDRL from 1)
  metric: arrival
  a: 'U(1, 2) m: IDRL'
  b: 'U(1, 2) m: DDPG, targets assigned at random: 3 training seeds'
  holds_if: a >= 1.16 * b
- claim: IDRL's arrival rate is at least 16% above DDPG's, U(3, 4) m
  metric: arrival
  a: 'U(3, 4) m: IDRL'
  b: 'U(3, 4) m: DDPG, targets assigned at random'
  holds_if: a >= 1.16 * b
- claim: IDRL's maximum navigation time is at least 15% below DDPG's, U(1, 2) m (DDPG from 3 training seeds, IDRL from 1)
  metric: max_time
  a: 'U(1, 2) m: IDRL'
  b: 'U(1, 2) m: DDPG, targets assigned at random: 3 training seeds'
  holds_if: a <= 0.85 * b
- claim: IDRL's maximum navigation time is at least 15% below DDPG's, U(3, 4) m
  metric: max_time
  a: 'U(3, 4) m: IDRL'
  b: 'U(3, 4) m: DDPG, targets assigned at random'
  holds_if: a <= 0.85 * b
- claim: IDRL's arrival rate is at least 16% above DDPG's, U(1, 2) m, DDPG read as targets allocated in advance
  metric: arrival
  a: 'U(1, 2) m: IDRL'
  b: 'U(1, 2) m: DDPG as the slides'' convergence slide reads, targets allocated in advance (IDRL''s phi and mu)'
  holds_if: a >= 1.16 * b
- claim: IDRL's maximum navigation time is at least 15% below DDPG's, U(1, 2) m, DDPG read as targets allocated in advance
  metric: max_time
  a: 'U(1, 2) m: IDRL'
  b: 'U(1, 2) m: DDPG as the slides'' convergence slide reads, targets allocated in advance (IDRL''s phi and mu)'
  holds_if: a <= 0.85 * b
- claim: IDRL's arrival rate is at least 16% above DDPG's, U(3, 4) m, DDPG read as targets allocated in advance
  metric: arrival
  a: 'U(3, 4) m: IDRL'
  b: 'U(3, 4) m: DDPG as the slides'' convergence slide reads, targets allocated in advance (IDRL''s phi and mu)'
  holds_if: a >= 1.16 * b
- claim: IDRL's maximum navigation time is at least 15% below DDPG's, U(3, 4) m, DDPG read as targets allocated in advance
  metric: max_time
  a: 'U(3, 4) m: IDRL'
  b: 'U(3, 4) m: DDPG as the slides'' convergence slide reads, targets allocated in advance (IDRL''s phi and mu)'
  holds_if: a <= 0.85 * b
rows:
- row: 'U(1, 2) m: IDRL'
  experiment: idrl_small
  algo: idrl
  agent: results/trained_agents/idrl/idrl_small_1/idrl_small.zip
  paper:
    arrival: 0.98
    max_time: 41.34
- row: 'U(1, 2) m: DDPG, targets assigned at random'
  curve_label: 'idrl_ddpg_small, seed 0'
  experiment: idrl_ddpg_small
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_small_1/idrl_ddpg_small.zip
- row: 'U(1, 2) m: DDPG, targets assigned at random: training seed 1'
  curve_label: 'idrl_ddpg_small, seed 1'
  experiment: idrl_ddpg_small
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_small_2/idrl_ddpg_small.zip
  trajectories: 0
- row: 'U(1, 2) m: DDPG, targets assigned at random: training seed 2'
  curve_label: 'idrl_ddpg_small, seed 2'
  experiment: idrl_ddpg_small
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_small_3/idrl_ddpg_small.zip
  trajectories: 0
- row: 'U(1, 2) m: DDPG, targets assigned at random: 3 training seeds'
  experiment: idrl_ddpg_small
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_small_1/idrl_ddpg_small.zip
  trajectories: 0
  pool:
  - 'U(1, 2) m: DDPG, targets assigned at random'
  - 'U(1, 2) m: DDPG, targets assigned at random: training seed 1'
  - 'U(1, 2) m: DDPG, targets assigned at random: training seed 2'
  paper:
    arrival: 0.82
    max_time: 48.62
- row: 'U(1, 2) m: DDPG as the slides'' convergence slide reads, targets allocated in advance (IDRL''s phi and mu)'
  experiment: idrl_small_assigned
  algo: idrl
  agent: results/trained_agents/idrl/idrl_small_assigned_1/idrl_small_assigned.zip
  paper:
    arrival: 0.82
    max_time: 48.62
  trajectories: 0
- row: 'U(1, 2) m: MADDPG, steering only'
  experiment: maddpg_small
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_small_1/maddpg_small.zip
  paper:
    arrival: 0.56
    max_time: 50.72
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
- row: 'U(3, 4) m: DDPG as the slides'' convergence slide reads, targets allocated in advance (IDRL''s phi and mu)'
  experiment: idrl_large_assigned
  algo: idrl
  agent: results/trained_agents/idrl/idrl_large_assigned_1/idrl_large_assigned.zip
  paper:
    arrival: 0.76
    max_time: 49.05
  trajectories: 0
- row: 'U(3, 4) m: MADDPG, steering only'
  experiment: maddpg_large
  algo: maddpg
  agent: results/trained_agents/maddpg/maddpg_large_1/maddpg_large.zip
  paper:
    arrival: 0.49
    max_time: 50.99
  trajectories: 0
notes: 'Two readings of the slides'' DDPG baseline. The flat one (rows "DDPG, targets assigned at random",
  zoo_configs/ddpg.yml) learns all the steering from the slides'' reward and reaches 0.097 / 0.115 of
  the targets; under the per-robot episode end (a robot''s episode, and its time cost, ends at its target:
  idrl_ddpg_small_robot, 1.5M agent-steps, not a row) it reaches 0.173 (python -m experiments.evaluate
  --algo ddpg --env idrl_ddpg_small_robot --n-episodes 100 --seed 2000000), so the episode''s bookkeeping
  is not what holds it back. The slides'' convergence slide describes their DDPG as "randomly allocate
  targets in advance; converge fast but gain less rewards than IDRL", which reads as IDRL''s own structure
  without the learned choice: straight for the target when its way is free, mu when an obstacle is within
  d_e, each robot going for the target the env assigned it (zoo_configs/idrl.yml idrl_*_assigned, IDRLPolicy
  target_choice=assigned, 1.5M agent-steps, training seed 0). That reading reaches 0.747 / 0.639 (slides
  0.82 / 0.76) where the flat one reaches a tenth of it, so the claims are checked against it too: IDRL''s
  arrival is 1.22x its arrival on U(1, 2) m (holds) and 1.16x on U(3, 4) m (0.7393 / 0.6393 = 1.156, just
  under the bound: does not hold); IDRL''s time is 0.77x (holds) and 0.86x (does not hold). One training
  seed a row: a claim across training seeds needs 3 (issue 16). The rows kept from before moved in the
  second or third digit (flat DDPG 0.092 -> 0.097) since this table was last written, at 936f76c, before
  later changes to the harness.

  max_time is the time the last target was reached, and the 60 s limit in episodes that did not reach
  every target (as the slides'' mean maximum navigation time must have counted them; max_time_complete
  averages only the completed episodes). Every constant of the env is ours (the slides publish none):
  a 30 x 30 m arena, 3 robots at 1 m/s, 10 obstacles; see the parameters below. Our times are therefore
  not on the slides'' scale: compare the rows'' ratios. Test episodes: 500 a row (the slides: 1000), for
  make reproduce-table''s 15-minute budget (the log of python -m experiments.reproduce --tables seed000_idrl
  gives each row''s time). DDPG (targets assigned at random in advance) and MADDPG learn steering from
  the slides'' reward alone: -1 a step, the team''s C1 only once every target is reached, no term for
  approaching a target; IDRL''s switch heads straight for the chosen target when its direction is clear,
  a prior the flat learners lack, which is our reading of why ours trail the slides'' DDPG and MADDPG
  far more than the slides'' table does. MADDPG''s implementation is checked on MPE simple_spread_v3 (results/tables/maddpg_simple_spread.md,
  made by make reproduce-beyond) against the published figure for MADDPG on that task: about -416 after
  60,000 episodes with the original openai/maddpg code, as run in github.com/marwanihab/RL_Testing_Noise_ASRN
  (README).

  The flat DDPG of U(1, 2) m from 3 training seeds (1.5M agent-steps each; seeds 1 and 2 3253 and 3229
  s beside three other trainings): arrival 0.097, 0.048 and 0.041, so it fails on every seed, and the
  claims against it on U(1, 2) m compare its 3 seeds with IDRL''s one.

  The rows beyond the slides (TD3, PPO, the two future-work rows, the switch cost, Q_ts given the targets''
  distances, the shaped rows, the scripted greedy), their claims and the analyses of target switching
  and of where IDRL loses its time are in seed000_idrl_beyond (make reproduce-beyond).'
