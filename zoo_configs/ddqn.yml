# Double DQN for seed 002 (experiments/algos/dqn_family.py), the DQN settings of
# zoo_configs/dqn.yml (8 env copies, batch 256, the target copied every 1000 gradient steps:
# see there why); horizon learning is HorizonReplayBuffer (runs of 10 consecutive
# transitions, our choice: the seed does not give the length).

ct_ddqn_baseline: &ct_ddqn
  env: collective_transport_v0
  env_kwargs: {layout: baseline}
  n_timesteps: !!float 8e6
  policy: MlpPolicy
  n_envs: 8
  learning_rate: !!float 1e-4
  buffer_size: 1000000
  learning_starts: 10000
  batch_size: 256
  gamma: 0.995
  train_freq: 1
  gradient_steps: 1
  target_update_interval: 32000
  exploration_fraction: 0.15
  exploration_initial_eps: 1.0
  exploration_final_eps: 0.01
  policy_kwargs: "dict(net_arch=[64, 128], optimizer_class=th.optim.RMSprop)"

ct_ddqn_horizon_baseline: &ct_horizon
  <<: *ct_ddqn
  replay_buffer_class: HorizonReplayBuffer
  replay_buffer_kwargs: "dict(horizon=10)"

ct_ddqn_obstacles:
  <<: *ct_ddqn
  env_kwargs: {layout: obstacles}

ct_ddqn_horizon_obstacles:
  <<: *ct_horizon
  env_kwargs: {layout: obstacles}

ct_ddqn_nstep_obstacles:          # beyond the paper: SB3's n-step returns (5 ticks)
  <<: *ct_ddqn
  env_kwargs: {layout: obstacles}
  n_steps: 5

ct_ddqn_nonconvex:
  <<: *ct_ddqn
  env_kwargs: {layout: nonconvex}

ct_ddqn_horizon_nonconvex:
  <<: *ct_horizon
  env_kwargs: {layout: nonconvex}

ct_ddqn_nonconvex_random:         # the seed's proposal: the V on the start-goal line
  <<: *ct_ddqn
  env_kwargs: {layout: nonconvex_random}

ct_ddqn_nonconvex_narrow:         # the seed's other proposal: an arena 5 m wide
  <<: *ct_ddqn
  env_kwargs: {layout: nonconvex_narrow}

# Issue 15's diagnosis of the non-convex failure: the team's return does not depend on
# its speed, only on where the object ends. Any motion towards the goal pays -1 a tick, at
# 0.001 m/s as at 0.1, so the one thing speed buys is the episode's end, T >= 1500 ticks
# away. With gamma 0.995 that end is worth gamma^T / (1 - gamma) = 0.1 against the -200 of
# drifting forever, and a detour round the V (ticks at -2) never pays; the learned values
# see even less, as each target copy adds one tick of backup (250 copies in 8M agent-steps:
# mean Q -160 at the start state, not -200). The paper's gamma (0.99997) looks 33,000
# ticks ahead. These rows look far enough ahead for the goal to count:
# - each action held for 10 ticks (the env's `hold`, a decision every 1 s; the paper's
#   action, +-0.001 m/s a tick, applied on each of its 10 ticks; a decision's reward is
#   the sum of its ticks' rewards, as frame skipping does in Atari): a backup spans 10
#   ticks, a random action moves a wheel by 0.01 m/s, and a gradient step costs a tenth;
# - gamma 0.997 a decision, 0.9997 a tick (3333 ticks ahead: arriving in 2500 ticks is
#   worth 1570 more than drifting);
# - the target copied every 500 gradient steps (16,000 decisions): 250 copies of 10
#   ticks each back up 2500 ticks;
# - 4M decisions = 40M ticks per robot, about 2200 episodes (the paper's budget: 1000).
# Result (seed 0, stopped by hand at 23 min): no learning. The baseline row ran 2.3M
# decisions (about 1300 episodes), the non-convex one 1.9M (1050); no training episode
# arrived, and from the second tenth on the team stood still (tenths' means -8946 to
# -9035). Q at the start state of test seed 1000000 (the baseline run's 1.2M checkpoint):
# -1325, its 9 actions within 0.56 of each other and the same argmax for the four robots.
# With the values growing by one decision's reward (-20) at each target copy, the TD
# errors are the values' common growth, far outside the Huber loss's quadratic zone, and
# the action-dependent part (under 0.05% of |Q|) is not learned: a longer horizon needs
# the values' scale taken out (ct_ddqn_nonconvex_shaped below).
ct_ddqn_baseline_hold10: &ct_ddqn_hold10
  <<: *ct_ddqn
  env_kwargs: {layout: baseline, hold: 10}
  n_timesteps: !!float 4e6
  gamma: 0.997
  target_update_interval: 16000

ct_ddqn_nonconvex_hold10:
  <<: *ct_ddqn_hold10
  env_kwargs: {layout: nonconvex, hold: 10}

# Beyond the paper (issue 15): the paper's gamma (0.99997), with the values' scale taken out
# by potential-based shaping (the env's `shaping`; Ng, Harada and Russell 1999). Phi is
# minus the object's path to the goal round the V, in ticks at v_max, so the shaped reward
# of carrying the object home at full speed is about 0 a tick (-2 + cos + 1), slower is
# less and standing still -2: the speed that ends the episode sooner is paid each tick,
# and the good policy's values are near 0 instead of growing to -1/(1 - gamma). Shaping
# with the learner's own gamma leaves the paper's optimal policies unchanged; the tables
# report the paper's reward. Epsilon decays over the first 1.2M agent-steps, as in row 8.
ct_ddqn_nonconvex_shaped: &ct_ddqn_shaped
  <<: *ct_ddqn
  gamma: &shaped_gamma 0.99997
  env_kwargs: {layout: nonconvex, shaping: 1.0, shaping_gamma: *shaped_gamma}
  n_timesteps: !!float 4e6
  exploration_fraction: 0.3

ct_ddqn_baseline_shaped:           # no V to pass: half the budget, epsilon over 0.6M
  <<: *ct_ddqn_shaped
  env_kwargs: {layout: baseline, shaping: 1.0, shaping_gamma: *shaped_gamma}
  n_timesteps: !!float 2e6

# Issue 15, the shaped rows' values after 4M agent-steps: Q at the start state -60 at 1M and
# -180 at 4M (seeds 0 and 2), still growing by about one tick's reward at each of the 125
# target copies, so the values have backed up ~125-250 ticks of the 2680 an arrival takes,
# and training success rises and falls again (seed 0's tenths: 0.52, 0.64, 0.60, 0.39, 0.24).
# Two ways to back values up faster, one change each against ct_ddqn_nonconvex_shaped:
ct_ddqn_nonconvex_shaped_target8k: # the target copied every 1000 gradient steps (500 copies)
  <<: *ct_ddqn_shaped
  target_update_interval: 8000

ct_ddqn_nonconvex_shaped_nstep10:  # SB3's 10-step returns: each backup spans 10 ticks
  <<: *ct_ddqn_shaped
  n_steps: 10

# Issue 15, the baseline rows' seeds (Table I rows 1-2): training success rises and falls
# again (DDQN seed 0's tenths 0.64, 0.90, 0.96, 0.38, 0.34; DQN seed 2's 1.00 to 0.07) with
# small TD losses (0.02-0.12: no divergence), and one seed of each never arrives. One change
# against ct_ddqn_baseline, 3 training seeds: the learning rate decays linearly to 0 (the RL
# Zoo's lin_ schedule), so late updates cannot undo a policy that arrives.
ct_ddqn_baseline_lin:
  <<: *ct_ddqn
  learning_rate: lin_1e-4

# Issue 15, why the seeds differ: along a greedy test episode the shipped baseline agents'
# best and second-best Q differ by a median of 0.003-0.004 on values of -140 to -200 (2e-5
# of |Q|), and the greedy action changes about every other tick: one wheel increment moves
# the return by less than the network's error in any one action's value. One change
# against ct_ddqn_baseline: the dueling network (experiments/policies/dueling.py), which
# learns the shared value and the actions' differences on separate heads.
ct_ddqn_baseline_dueling:
  <<: *ct_ddqn
  policy: DuelingMlpPolicy

# The dueling network learns (3 training seeds: 13% failure against the plain one's 46%,
# experiments/tables/seed002_baseline_tries.yaml) and then loses it: seeds 1 and 2 succeed
# in 97-100% of their training episodes from about 2M agent-steps and fall to 0% and 69%
# in the last tenth. One change against ct_ddqn_baseline_dueling: the learning rate
# decaying linearly to 0, so that late updates move the network less.
ct_ddqn_baseline_dueling_lin:
  <<: *ct_ddqn
  policy: DuelingMlpPolicy
  learning_rate: lin_1e-4

# The dueling network's collapse (above), a second one-change try: SB3's replay buffer is
# FIFO, and 1M agent-steps hold the last ~55-120 episodes, so once the team arrives in
# every episode the transitions of failing (drifting, pushing the wrong way) states leave
# the buffer and their values are no longer trained. One change against
# ct_ddqn_baseline_dueling: a buffer of 8M agent-steps, the whole run.
ct_ddqn_baseline_dueling_buf8m:
  <<: *ct_ddqn
  policy: DuelingMlpPolicy
  buffer_size: 8000000

# Why the dueling runs lose what they learned (their monitor.csv, tenths of training): the
# episodes of the collapse time out at 4500 ticks while the object still moves towards the
# goal (seed 1's last tenth: mean -2 + cos = -1.19 a tick, cos 0.81; dueling_lin seed 1:
# cos 0.96), so the team did not turn away, it slowed down. The reward (-2 + cos a tick)
# pays direction and not speed; speed pays only through the episode's end, and at gamma
# 0.995 arriving 100 ticks earlier is worth 0.4 at the start state
# (transport_diagnosis_*: the discount), below the network's error: the policy drifts to
# slower pushes until it times out. One idea against ct_ddqn_baseline_dueling: look far
# enough ahead for speed to count, gamma 0.999 (arriving 100 ticks earlier worth 32.7),
# with backups that reach that far: each target copy is one Bellman backup, and the run's
# 250 copies back a 1-step return up 250 ticks of the ~2000 an arrival takes; 10-step
# returns (SB3's n_steps) back it up 2500.
ct_ddqn_baseline_dueling_g999_n10:
  <<: *ct_ddqn
  policy: DuelingMlpPolicy
  gamma: 0.999
  n_steps: 10
# Result (seed 1, stopped by hand at 4.4M agent-steps, 11 min): no learning, no training
# episode arrived (tenths' team reward -8884 to -9111: standing still). Q at the start state
# of test seed 1000000 (checkpoints 1M / 2.8M / 4.4M): -550 / -1172 / -1500, falling
# towards standing still's -2000, the 9 actions within 0.35-1.08 of each other and the
# same greedy action for the four robots (the forces cancel): at gamma 0.999 the values
# grow 10x and the direction term the dueling network learns from at 0.995 drowns again.

# The dueling network on the V (issue 15: dueling on the rows a claim compares), one change
# each: against Table I row 8 (ct_ddqn_nonconvex) and against the shaped row (the paper's
# gamma with potential shaping, ct_ddqn_nonconvex_shaped, which passes the V in 45% of its
# test episodes from 3 seeds). Neither trained yet: the runs went to the recipe below.
ct_ddqn_nonconvex_dueling:
  <<: *ct_ddqn
  env_kwargs: {layout: nonconvex}
  policy: DuelingMlpPolicy

ct_ddqn_nonconvex_shaped_dueling:
  <<: *ct_ddqn_shaped
  policy: DuelingMlpPolicy

# Result of ct_ddqn_baseline_dueling_buf8m (seed 1, 8M agent-steps): the whole-run buffer
# delays the loss, it does not prevent it. Training tenths (experiments.analysis.transport's
# table): 100% arrivals in tenths 2-7 with mean episodes of 2353-2950 ticks, then 97%, 84%,
# 70%, the episodes growing to 3604 ticks and the timeouts still carrying the object towards
# the goal (-1.02 to -1.04 a tick): the slowdown again, as with the 1M buffer (seed 1 there:
# 100% in tenths 4-7, 0% in 9-10). Seed 0 stopped by hand at 2M: the try was answered.
#
# Speed paid on every tick (issue 15, beyond the paper): the env's potential shaping with the
# paper's gamma, learned at gamma 0.995. F = 0.99997 Phi(s') - Phi(s), Phi minus the path to
# the goal in ticks at v_max, pays about +1 a tick carrying at full speed and 0 standing
# still; shaping with gamma near 1 leaves the paper's (nearly undiscounted, 0.99997) optimal
# policies unchanged, while the learner's 0.995 keeps the values small (the good policy's
# near 0): speed is then worth up to 1 a tick to every decision, not 0.4 per 100 ticks at the
# start. One change against ct_ddqn_baseline_dueling; the tables report the paper's reward.
ct_ddqn_baseline_dueling_progress: &ct_ddqn_dueling_progress
  <<: *ct_ddqn
  policy: DuelingMlpPolicy
  env_kwargs: {layout: baseline, shaping: 1.0, shaping_gamma: 0.99997}

# Result (3 training seeds, 1243 / 1245 / 1285 s; experiments/tables/seed002_baseline_tries.yaml):
# test failure 6.25% / 0% / 8.75% (pooled 5.0%), the paper's team reward -1974 pooled (the
# paper's DDQN -2219, DQN -1788). Seed 1 learns and keeps it: 100% arrivals in tenths 7-10
# (99% in the eighth), episodes shortening to 1162-1355 ticks (the dueling network without
# shaping: 2373 ticks at its best, then 4500); its best of the last 20 checkpoints (6M) earns
# -1315 on validation episodes, the last one -2749.
ct_ddqn_horizon_baseline_dueling_progress: # Table I row 3 with the recipe
  <<: *ct_ddqn_dueling_progress
  replay_buffer_class: HorizonReplayBuffer
  replay_buffer_kwargs: "dict(horizon=10)"

ct_ddqn_horizon_obstacles_dueling_progress: # Table I row 5 with the recipe
  <<: *ct_ddqn_dueling_progress
  env_kwargs: {layout: obstacles, shaping: 1.0, shaping_gamma: 0.99997}
  replay_buffer_class: HorizonReplayBuffer
  replay_buffer_kwargs: "dict(horizon=10)"

ct_ddqn_nonconvex_dueling_progress: # Phi round the V: the recipe on Table I row 8
  <<: *ct_ddqn_dueling_progress
  env_kwargs: {layout: nonconvex, shaping: 1.0, shaping_gamma: 0.99997}
# Result (seed 0, 8M agent-steps): few teams pass the V. Training arrivals by tenths 0, 0, 0,
# 0, 0, 0, 5%, 0, 0, 0, while the share of episodes whose object entered the V's pocket grows
# from 0 to 41-59% in the last three tenths: the team learns to carry the object towards the
# goal, fast, and into the trap. Its checkpoint from 5.8M passes the V in 11.25% of the test
# episodes (experiments/tables/seed002_recipe.yaml; row 8's plain DDQN: none).

ct_ddqn_obstacles_dueling_progress: # Table I row 4 with the recipe (Phi: straight to the goal)
  <<: *ct_ddqn_dueling_progress
  env_kwargs: {layout: obstacles, shaping: 1.0, shaping_gamma: 0.99997}
# Result (seed 0, 1500 s): no training episode arrived (tenths' team reward -1.65 to -2.00 a
# tick); the chosen checkpoint (7.2M) moves the object 0.05 m in the 4500 ticks of test seeds
# 1000000 and 1000001: it never learned to carry, it did not get stuck at a cylinder. Seed 0
# is the slow one on the baseline too (3-5% arrivals in tenths 2-4, 31% in the fifth).

# Issue 15, one change on the recipe: cos(goal angle) in the observation (the env's goal_cos;
# zoo_configs/dqn.yml, ct_dqn_baseline_dueling_progress_cos, says why). Row 4's recipe learns
# to carry on 2 training seeds of 3.
ct_ddqn_obstacles_dueling_progress_cos:
  <<: *ct_ddqn_dueling_progress
  env_kwargs: {layout: obstacles, shaping: 1.0, shaping_gamma: 0.99997, goal_cos: true}
