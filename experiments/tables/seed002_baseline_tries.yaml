table: seed002_baseline_tries
title: 'Seed 002, beyond the paper: the baseline DDQN, one change a row'
source: 'none: issue 15''s tries to make Table I''s baseline DDQN (row 2) learn on every
  training seed, each against that row''s own 3 seeds'
metrics:
- team_reward
- failure
- success
- ticks
n_episodes: 80
n_parallel: 100
trajectories: 0
curves:
- y: team_reward
  x: steps
  window: 20
  name: team_reward
  title: 'Baseline DDQN: the team reward per training episode (mean of 20)'
rows:
- row: 'DDQN (Table I row 2), training seed 0'
  curve_label: 'DDQN, seed 0'
  experiment: ct_ddqn_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_1/best_model.zip
- row: 'DDQN (Table I row 2), training seed 1'
  curve_label: 'DDQN, seed 1'
  experiment: ct_ddqn_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_2/best_model.zip
- row: 'DDQN (Table I row 2), training seed 2'
  curve_label: 'DDQN, seed 2'
  experiment: ct_ddqn_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_3/best_model.zip
- row: 'DDQN (Table I row 2): 3 training seeds'
  experiment: ct_ddqn_baseline
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_1/best_model.zip
  pool:
  - 'DDQN (Table I row 2), training seed 0'
  - 'DDQN (Table I row 2), training seed 1'
  - 'DDQN (Table I row 2), training seed 2'
- row: 'the learning rate decaying linearly to 0, training seed 0'
  curve_label: 'learning rate to 0, seed 0'
  experiment: ct_ddqn_baseline_lin
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_lin_1/best_model.zip
- row: 'the dueling network, training seed 0'
  curve_label: 'dueling, seed 0'
  experiment: ct_ddqn_baseline_dueling
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_1/best_model.zip
- row: 'the dueling network, training seed 1'
  curve_label: 'dueling, seed 1'
  experiment: ct_ddqn_baseline_dueling
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_2/best_model.zip
- row: 'the dueling network, training seed 2'
  curve_label: 'dueling, seed 2'
  experiment: ct_ddqn_baseline_dueling
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_3/best_model.zip
- row: 'the dueling network: 3 training seeds'
  experiment: ct_ddqn_baseline_dueling
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_1/best_model.zip
  pool:
  - 'the dueling network, training seed 0'
  - 'the dueling network, training seed 1'
  - 'the dueling network, training seed 2'
- row: 'the dueling network, the learning rate decaying linearly to 0, training seed 0'
  curve_label: 'dueling, rate to 0, seed 0'
  experiment: ct_ddqn_baseline_dueling_lin
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_lin_1/best_model.zip
- row: 'the dueling network, the learning rate decaying linearly to 0, training seed 1'
  curve_label: 'dueling, rate to 0, seed 1'
  experiment: ct_ddqn_baseline_dueling_lin
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_lin_2/best_model.zip
- row: 'the dueling network, the learning rate decaying linearly to 0, training seed 2'
  curve_label: 'dueling, rate to 0, seed 2'
  experiment: ct_ddqn_baseline_dueling_lin
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_lin_3/best_model.zip
- row: 'the dueling network, the learning rate decaying linearly to 0: 3 training seeds'
  experiment: ct_ddqn_baseline_dueling_lin
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_lin_1/best_model.zip
  pool:
  - 'the dueling network, the learning rate decaying linearly to 0, training seed 0'
  - 'the dueling network, the learning rate decaying linearly to 0, training seed 1'
  - 'the dueling network, the learning rate decaying linearly to 0, training seed 2'
- row: 'the dueling network, a replay buffer of the whole run (8M), training seed 1'
  curve_label: 'dueling, 8M buffer, seed 1'
  experiment: ct_ddqn_baseline_dueling_buf8m
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_buf8m_1/best_model.zip
- row: 'the dueling network and potential shaping of the paper''s gamma, training seed 0'
  curve_label: 'dueling + shaping, seed 0'
  experiment: ct_ddqn_baseline_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_progress_1/best_model.zip
- row: 'the dueling network and potential shaping of the paper''s gamma, training seed 1'
  curve_label: 'dueling + shaping, seed 1'
  experiment: ct_ddqn_baseline_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_progress_2/best_model.zip
- row: 'the dueling network and potential shaping of the paper''s gamma, training seed 2'
  curve_label: 'dueling + shaping, seed 2'
  experiment: ct_ddqn_baseline_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_progress_3/best_model.zip
- row: 'the dueling network and potential shaping of the paper''s gamma: 3 training seeds'
  experiment: ct_ddqn_baseline_dueling_progress
  algo: ddqn
  agent: results/trained_agents/ddqn/ct_ddqn_baseline_dueling_progress_1/best_model.zip
  pool:
  - 'the dueling network and potential shaping of the paper''s gamma, training seed 0'
  - 'the dueling network and potential shaping of the paper''s gamma, training seed 1'
  - 'the dueling network and potential shaping of the paper''s gamma, training seed 2'
claims:
- claim: potential shaping lets the dueling network fail less often (3 training seeds each)
  metric: failure
  a: 'the dueling network and potential shaping of the paper''s gamma: 3 training seeds'
  b: 'the dueling network: 3 training seeds'
  holds_if: a better than b
- claim: potential shaping gives the dueling network a higher team reward, the paper's (3 training seeds each)
  metric: team_reward
  a: 'the dueling network and potential shaping of the paper''s gamma: 3 training seeds'
  b: 'the dueling network: 3 training seeds'
  holds_if: a better than b
- claim: the dueling network fails less often than the plain one (3 training seeds each)
  metric: failure
  a: 'the dueling network: 3 training seeds'
  b: 'DDQN (Table I row 2): 3 training seeds'
  holds_if: a better than b
- claim: the dueling network earns a higher team reward than the plain one (3 training seeds each)
  metric: team_reward
  a: 'the dueling network: 3 training seeds'
  b: 'DDQN (Table I row 2): 3 training seeds'
  holds_if: a better than b
- claim: the decaying learning rate lets the dueling network fail less often (3 training seeds each)
  metric: failure
  a: 'the dueling network, the learning rate decaying linearly to 0: 3 training seeds'
  b: 'the dueling network: 3 training seeds'
  holds_if: a better than b
- claim: the decaying learning rate gives the dueling network a higher team reward (3 training seeds each)
  metric: team_reward
  a: 'the dueling network, the learning rate decaying linearly to 0: 3 training seeds'
  b: 'the dueling network: 3 training seeds'
  holds_if: a better than b
notes: 'Issue 15''s tries at making the baseline DDQN of Table I (row 2) learn on every training
  seed: each row changes one thing against zoo_configs/ddqn.yml''s ct_ddqn_baseline (8 env copies, 8M
  agent-steps, lr 1e-4 RMSprop, gamma 0.995, the best of the last 20 checkpoints on validation episodes
  by team reward, as for Table I). Test episodes: the seeds of Table I (1000000...1000079); the plain rows
  are Table I''s agents, and their numbers here agree with Table I''s failure rates exactly and with its
  team rewards to 0.05% (the two were written on different machines: the greedy action''s Q gaps of
  about 0.003 flip on the last bits of the float sums). Why the seeds differ: along a greedy test
  episode the plain agents'' best and second-best Q differ by a median of 0.003-0.004 on values of -140
  to -200, so which wheel increment wins is decided by the network''s error. The learning rate decaying linearly to 0 (ct_ddqn_baseline_lin, one training seed,
  3350 s on a busy machine) fails none of its test episodes where plain seed 0 fails 3.75%, but its
  training curve rises and falls as the plain ones do (share of successful training episodes by tenths
  of training 0, 0, 0.02, 0.13, 0.32, 0.49, 0.15, 0.02, 0.07, 0.09), so it got no more seeds. The dueling
  network (ct_ddqn_baseline_dueling, experiments/policies/dueling.py: Q = V + A - mean A, Wang et al.
  2016 eq. 9) separates the state''s value from the small advantages of the 9 actions: seed 0''s median
  action gap along its greedy test episode is 0.025 (90th percentile 2.0, on a mean best Q of -155)
  against plain seed 0''s 0.0028 (0.056, on -154), in results/tables/transport_diagnosis_ct_ddqn_baseline_1_best_model.md
  and ..._dueling_1_best_model.md (python -m experiments.analysis.transport --algo ddqn --env
  <experiment> --model results/trained_agents/ddqn/<run>/best_model.zip); the greedy action still
  changes in 48-49% of the ticks for both. Over 3 training seeds each it fails 13.3% of the test episodes (seeds 40%, 0%, 0%) against the
  plain network''s 45.8% (3.75%, 33.75%, 100%), with team reward -3123 against -4514: both claims hold
  on the pooled intervals, and the worst dueling seed (40%) is still better than the worst plain one
  (100%); two of three dueling seeds meet issue 15''s target (failure <= 5%), against one of three plain
  ones, and none reaches the paper''s -1788 to -2219 (best -2440). Training took 3228, 1239 and 1264 s
  (seed 0 beside other trainings on a slower day; seeds 1 and 2 two at a time on this machine).
  What is left: every run, plain or dueling, learns and then loses it. Dueling seeds 1 and 2 succeed in
  97-100% of their training episodes from about 2M agent-steps and fall to 0% (seed 1) and 69% (seed 2)
  in the last tenth, so the checkpoint chosen from the last 20 decides much of a row. The
  dueling network with the learning rate decaying linearly to 0 (ct_ddqn_baseline_dueling_lin, 1541,
  1520 and 1478 s, two at a time) does not stop that: seed 1 succeeds in 98-100% of its training
  episodes from the second to the sixth tenth and falls to 9% in the ninth, with its rate already below
  a third of the start. Its test failures are 13.75%, 0% and 5% (pooled 6.25%) against the dueling
  network''s 40%, 0%, 0% (13.3%), with team reward -3421 against -3123: neither claim holds on the
  pooled intervals, so the decaying rate is not shown to help. Seeds 1 and 2
  trained in logs/ddqn/ct_ddqn_baseline_dueling_1 and _2 of a fresh checkout (their
  checkpoint_selection.yml names those folders) and were shipped as _2 and _3 (make ship SHIP_AS=...).
  Why every run loses it (the training log by tenths, python -m experiments.analysis.transport ...
  --run <run>; for dueling seed 1 in results/tables/transport_diagnosis_ct_ddqn_baseline_dueling_2_best_model.md):
  100% arrivals in tenths 4-7 at 2373-2792 ticks, then 70%, 0%, 0%, and the timeouts of the last
  tenths still carry the object towards the goal at -1.12 to -1.19 a tick (standing still: -2), so
  the team slows down, it does not turn away. The paper''s reward, -2 + cos(alpha) a tick, pays
  direction and not speed, and at gamma 0.995 arriving 100 ticks earlier is worth 0.4 at the start
  state. Two tries against that, one change each against the dueling network: a replay buffer of the
  whole run (ct_ddqn_baseline_dueling_buf8m, seed 1 only, 1199 s) delays the slowdown (100% arrivals
  in tenths 2-7, then 97%, 84%, 70% with episodes growing to 3604 ticks) and does not stop it; its
  checkpoint from 4.2M fails no test episode at -2392. Gamma 0.999 with 10-step returns
  (ct_ddqn_baseline_dueling_g999_n10, seed 1, stopped by hand at 4.4M agent-steps, not shipped) does
  not learn: no training episode arrived, Q at the start state fell to -1500 with the 9 actions within
  0.5-1.1 of each other and one greedy action for all four robots. The env''s potential shaping with
  the paper''s gamma, learned at 0.995 (ct_ddqn_baseline_dueling_progress: F = 0.99997 Phi(s'') -
  Phi(s), Phi minus the path to the goal in ticks at v_max, about +1 a tick at full speed; the
  paper''s near-undiscounted optimal policies unchanged), pays speed on every tick: seed 1 arrives in
  100% of its training episodes from the seventh tenth to the end at 1162-1355 ticks. From 3 training
  seeds (1243, 1245, 1285 s, two at a time) it fails 6.25%, 0% and 8.75% of the test episodes (pooled
  5.0%) with the paper''s team reward -2706, -1298, -1919 (pooled -1974; the paper''s DDQN -2219, DQN
  -1788): both claims against the dueling network hold. Seeds 0 and 2 still lose some episodes late
  in training (their last tenths 91-92% arrivals), so the chosen checkpoint still matters.'
part: beyond
