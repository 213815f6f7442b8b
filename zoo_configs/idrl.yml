# Interlaced DRL for seed 000 (experiments/algos/idrl.py), in the RL Zoo format; the
# slides give no hyperparameters, so these are ours: the three networks 64-64 (ReLU,
# Adam, lr 1e-3), batch 256, buffer 300k, polyak 0.005, gamma 0.99, epsilon 1 -> 0.05
# over 30 % of training, Gaussian noise 0.2 on mu; 4 env copies (12 robots), two
# gradient steps per step of the 12. 1.5M agent-steps (500k env steps, about 1000
# episodes). d_e / beam range = 2 m / 5 m = 0.4.

idrl_small: &idrl                 # obstacles U(1, 2) m
  env: idrl_navigation_v0
  env_kwargs: {obstacle_size: "1-2"}
  n_timesteps: !!float 1.5e6
  policy: IDRLPolicy
  n_envs: 4
  learning_rate: !!float 1e-3
  buffer_size: 300000
  learning_starts: 10000
  batch_size: 256
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 2
  exploration_fraction: 0.3
  exploration_initial_eps: 1.0
  exploration_final_eps: 0.05
  noise_type: normal
  noise_std: 0.2
  policy_kwargs: "dict(n_targets=3, n_beams=7, switch_distance=0.4)"

idrl_large:                       # obstacles U(3, 4) m
  <<: *idrl
  env_kwargs: {obstacle_size: "3-4"}

idrl_small_5:                     # the slides' future work: 5 robots, 5 targets (retrained)
  <<: *idrl
  env_kwargs: {obstacle_size: "1-2", n_robots: 5, n_targets: 5}
  policy_kwargs: "dict(n_targets=5, n_beams=7, switch_distance=0.4)"

idrl_small_shared:                # the slides' future work: robots announce their targets
  <<: *idrl
  env_kwargs: {obstacle_size: "1-2", share_choices: true}

# Beyond the slides (issue 16): IDRL's choice flickers (226 of 243 changes of target in one
# episode were A-B-A reversals). A cost of 1 for each change of the announced target while
# the old one is unreached, with the robot's own last choice in its state (the env's
# switch_cost), so that the stateless Q_ts can learn to keep a choice.
idrl_small_switch:
  <<: *idrl
  env_kwargs: {obstacle_size: "1-2", switch_cost: 1.0}

idrl_large_switch:
  <<: *idrl
  env_kwargs: {obstacle_size: "3-4", switch_cost: 1.0}

# The switch-cost agents with one change to what Q_ts sees (issue 16; the policy's
# ts_features): beside the state, per target the robot's own distance and the nearest
# other robot's, in units of 10 m (distance_gain 4.24 = 42.4 m / 10 m). The state reads a
# target 1 m away as 0.024, in the robot frame; results/tables/seed000_idrl_factors.md
# finds Q_ts picking the nearest free target in only 56% / 47% of the steps with a choice.
idrl_small_switch_dist: &idrl_dist
  <<: *idrl
  env_kwargs: {obstacle_size: "1-2", switch_cost: 1.0}
  policy_kwargs: "dict(n_targets=3, n_beams=7, switch_distance=0.4, ts_features='distances', n_robots=3, distance_gain=4.24)"

idrl_large_switch_dist:
  <<: *idrl_dist
  env_kwargs: {obstacle_size: "3-4", switch_cost: 1.0}

# idrl_*_switch_dist with one change (issue 16): c_target 20, paid to a robot reaching a target
# nobody had reached (the env's c_target). The distance agents duplicate targets as often as
# the nearest-target rule would (a probe: 0.55 of the steps against 0.55 on U(3, 4) m): under
# the team's -1 a step a duplicate costs the chooser nothing of its own. 20 a target, a fifth
# of C1, is worth about 7 at 100 steps ahead (gamma 0.99), against the first IDRL's median top-two gap
# between Q_ts values of 1.08 (issue 16).
idrl_small_switch_dist_first:
  <<: *idrl_dist
  env_kwargs: {obstacle_size: "1-2", switch_cost: 1.0, c_target: 20.0}

idrl_large_switch_dist_first:
  <<: *idrl_dist
  env_kwargs: {obstacle_size: "3-4", switch_cost: 1.0, c_target: 20.0}

# idrl_small_switch_dist with one change (issue 16): the env's potential-based shaping
# (Phi minus the distance to the nearest unreached target in steps at 1 m/s), the shaping
# under which the flat DDPG learns (zoo_configs/ddpg.yml idrl_ddpg_small_shaped), so that the
# slides' IDRL-against-DDPG claims can be checked with both given it.
idrl_small_switch_dist_shaped:
  <<: *idrl_dist
  env_kwargs: {obstacle_size: "1-2", switch_cost: 1.0, shaping: 1.0, shaping_gamma: 0.99}

idrl_large_switch_dist_shaped:
  <<: *idrl_dist
  env_kwargs: {obstacle_size: "3-4", switch_cost: 1.0, shaping: 1.0, shaping_gamma: 0.99}

# Learning per CPU-second (issue 15's lever on IDRL): idrl_small_switch_dist with 16 env
# copies (48 robots a step) and two gradient steps of batch 512 a step, a quarter of the
# gradient steps at twice the batch (each transition sampled about 21 times, not 43); the
# rest as there. make bench measures its agent-steps/s beside idrl_small's; a training
# beside idrl_small_switch_dist's rows says whether it learns as much per agent-step.
idrl_small_switch_dist_16env:
  <<: *idrl_dist
  n_envs: 16
  batch_size: 512

# idrl_small_switch under the per-robot reading (issue 16; the env's episode_end, one
# change): a robot's own episode, and its time cost, ends at a target it may claim, so
# Q_ts is paid for a target the robot reaches before the others. Read against
# results/tables/seed000_idrl_factors.md: the learned choice, not the steering, is where
# IDRL loses its time to the nearest-target greedy.
idrl_small_switch_robot:
  <<: *idrl
  env_kwargs: {obstacle_size: "1-2", switch_cost: 1.0, episode_end: robot}

# The slides' DDPG baseline read as their convergence slide describes it, "randomly
# allocate targets in advance; converge fast but gain less rewards than IDRL" (issue 16):
# IDRL's straight phi and avoidance mu, each robot going for the target the env gave it
# (target_assignment: random), Q_ts with that one choice (target_choice: assigned).
# Against the flat DDPG of zoo_configs/ddpg.yml, which learns all the steering itself.
idrl_small_assigned: &idrl_assigned
  <<: *idrl
  env_kwargs: {obstacle_size: "1-2", target_assignment: random}
  policy_kwargs: "dict(n_targets=3, n_beams=7, switch_distance=0.4, target_choice='assigned')"

idrl_large_assigned:
  <<: *idrl_assigned
  env_kwargs: {obstacle_size: "3-4", target_assignment: random}
