table: seed002_shaping_tries
title: 'Seed 002, beyond the paper: the shaped non-convex DDQN, one change a row'
source: 'none: issue 15''s tries to back the shaped row''s values up faster (Table I,
  ''beyond: non-convex, DDQN with the paper''''s gamma and potential shaping''), training seed 0 each'
metrics:
- team_reward
- failure
- success
- ticks
- entered_v
n_episodes: 40
n_parallel: 100
trajectories: 0
curves:
- y: team_reward
  x: steps
  window: 20
  name: team_reward
  title: 'Non-convex, shaped DDQN: the paper''s team reward per training episode, seed 0 (mean of 20)'
rows:
- row: 'the shaped row (Table I), seed 0'
  curve_label: 'shaped: target every 4000 gradient steps, 1-step returns'
  experiment: ct_ddqn_nonconvex_shaped
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_shaped_1/best_model.zip
- row: 'the target network copied every 1000 gradient steps (not 4000)'
  curve_label: 'target every 1000 gradient steps'
  experiment: ct_ddqn_nonconvex_shaped_target8k
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_shaped_target8k_1/best_model.zip
- row: 'SB3''s 10-step returns (not 1-step)'
  curve_label: '10-step returns'
  experiment: ct_ddqn_nonconvex_shaped_nstep10
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_nonconvex_shaped_nstep10_1/best_model.zip
notes: 'Why these tries: after 4M agent-steps the shaped row''s values were still growing
  (Q at test seed 1000000''s start state about -60 at 1M and -180 at 4M, for seeds 0 and 2),
  by about one backup at each of its 125 target copies, and its training success rose and
  fell again (seed 0: 52%, 64%, 60%, 60%, 39% and 24% of the training episodes arrived in
  the fifth to the last tenth of its training). Each row here changes one thing against the shaped row
  (zoo_configs/ddqn.yml), both to back the values up faster: the target network copied
  4x as often (500 copies in 4M agent-steps), or SB3''s n-step returns over 10 ticks.
  Training seed 0 each, 4M agent-steps (38.5 and 40.3 minutes, beside one or two other
  trainings); every row tests its best checkpoint from make select-checkpoint (metric
  team_reward) on the first 40 of Table I''s test seeds. Neither try had a training
  episode arrive in 4M agent-steps (the shaped row''s training seeds 0, 1 and 2 had their
  first at 0.72M, 1.01M and 3.60M agent-steps, and 300, 204 and 16 of their 992, 952 and 864
  robot-episodes arrived), and their best checkpoints fail every test episode (the
  shaped row: 30.0% here, 23.8% on Table I''s 80), so on this seed both are worse; one seed
  cannot say whether they are worse in general, as the shaped row''s own seed 2 shows.'
part: beyond
