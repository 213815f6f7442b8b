# DQN for seed 002 (collective transport), off the shelf from SB3, in the RL Zoo format.
# The authors' code (docs/sources/seed002.md): MLP 64-128, ReLU, RMSprop, lr 1e-4, epsilon 1 -> 0.01,
# batch 100, buffer 1e5, the target copied every 1000 steps. Ours where it differs:
# - gamma 0.995, not 0.99997 (values of -2 a tick over a 33,000-tick horizon, -66,000,
#   swamp the differences the team must learn; 0.995 looks 200 ticks = 20 s ahead);
#   SB3's Huber loss, not MSE;
# - learning per CPU-second (issue 15): 8 env copies stepped together (32 robot
#   transitions a step), one gradient step of batch 256 per step; make bench measures
#   it beside the first config (ct_dqn_baseline_1env);
# - the target is copied every 32,000 agent-steps, 1000 gradient steps (the authors'
#   "every 1000 steps", read as their updates; SB3 counts the interval in agent-steps,
#   32 a step here). Each copy lets the Q-values grow by one factor gamma, as in value
#   iteration, so they reach their scale slowly (mean Q at the start state -95 after 2M
#   agent-steps) and the early targets are nearly the immediate reward, the direction
#   term cos(alpha) the team can learn from. Copied every 4000 agent-steps instead
#   (make train ALGO=dqn EXP=ct_dqn_baseline ARGS="-n 4000000 -params
#   target_update_interval:4000 exploration_fraction:0.3"), Q reached -281 by 1.2M, the
#   greedy robots all chose one action (whose forces cancel) and none of 112 training
#   episodes arrived in 2.0M agent-steps, where the copy every 32,000 had its first
#   arrival in episode 40 (0.7M). make transport-diagnosis prints these Q-values;
# - epsilon from 1 to 0.01 over the first 1.2M agent-steps (15% of 8M);
# - buffer 1e6 transitions (about 55 episodes of the four robots; 1e5 held 5.5).
# The shared network sees each robot's own observation (parameter sharing).

ct_dqn_baseline: &ct_dqn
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

ct_dqn_obstacles:                 # the paper's claim that DQN fails to learn here (its rows
  <<: *ct_dqn                     # drop DQN from then on): checked with the same settings
  env_kwargs: {layout: obstacles}

ct_dqn_baseline_1env:             # the first config (1 env copy, a gradient step of 100 every
  <<: *ct_dqn                     # 2 ticks): make bench's peer for the config above
  n_envs: 1
  buffer_size: 100000
  batch_size: 100
  train_freq: 2
  target_update_interval: 1000

ct_dqn_baseline_dv10:             # beyond the paper, a diagnostic: wheel increments of 0.01 m/s
  <<: *ct_dqn                     # (10 to full speed, the paper's 100), the rest unchanged
  env_kwargs: {layout: baseline, dv: 0.01}

# Issue 15: Table I's DQN rows (1 and the obstacles check) with the recipe that made the
# baseline DDQN learn and keep it (zoo_configs/ddqn.yml, ct_ddqn_baseline_dueling_progress):
# the dueling network and potential shaping of the paper's gamma, learned at gamma 0.995.
# The same two changes against ct_dqn_baseline, so DQN and DDQN are compared as the paper
# compares them: one recipe, the target the only difference.
ct_dqn_baseline_dueling_progress: &ct_dqn_dueling_progress
  <<: *ct_dqn
  policy: DuelingMlpPolicy
  env_kwargs: {layout: baseline, shaping: 1.0, shaping_gamma: 0.99997}

ct_dqn_obstacles_dueling_progress:
  <<: *ct_dqn_dueling_progress
  env_kwargs: {layout: obstacles, shaping: 1.0, shaping_gamma: 0.99997}

# Issue 15, one change on the recipe: cos(goal angle) in the observation (the env's goal_cos).
# The recipe's DQN fails 5% / 5% / 22.5% of the baseline's test episodes over 3 training seeds
# (seed 2 still learning at 8M); the front robot's goal angle sits at the +-pi wrap, flipping
# sign under the slightest turn while its role, reversing, does not.
ct_dqn_baseline_dueling_progress_cos:
  <<: *ct_dqn_dueling_progress
  env_kwargs: {layout: baseline, shaping: 1.0, shaping_gamma: 0.99997, goal_cos: true}
