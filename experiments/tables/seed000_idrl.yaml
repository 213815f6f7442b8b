table: seed000_idrl
title: 'Seed 000: cooperative navigation to scattered targets, arrival rate and maximum navigation time'
source: 'seed 000 (Jin et al., ICASSP 2019), slides'' table: 1000 test episodes, mean arrival rate and
  mean maximum navigation time'
metrics:
- arrival
- max_time
- collision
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
  title: 'Seed 000 convergence curves, U(1, 2) m: episode reward of a robot (mean of 50)'
claims:
- claim: IDRL's arrival rate is at least 16% above DDPG's, U(1, 2) m
  metric: arrival
  a: 'U(1, 2) m: IDRL'
  b: 'U(1, 2) m: DDPG, targets assigned at random'
  holds_if: a >= 1.16 * b
- claim: IDRL's maximum navigation time is at least 15% below DDPG's, U(1, 2) m
  metric: max_time
  a: 'U(1, 2) m: IDRL'
  b: 'U(1, 2) m: DDPG, targets assigned at random'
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
  experiment: idrl_ddpg_small
  algo: ddpg
  agent: results/trained_agents/ddpg/idrl_ddpg_small_1/idrl_ddpg_small.zip
  paper:
    arrival: 0.82
    max_time: 48.62
notes: 'max_time is the time the last target was reached, and the 60 s limit in episodes

  that did not reach every target (as the slides'' mean maximum navigation time must have counted

  them; max_time_complete averages only the completed episodes). Every constant of the env is

  ours (the slides publish none): a 30 x 30 m arena, 3 robots at 1 m/s, 10 obstacles; see the

  parameters below. Our times are therefore not on the slides'' scale: compare the rows'' ratios. Test
  episodes: 500 a row (the slides: 1000) so that all tables of make reproduce-table fit in 15 minutes
  on 2 cores.'
