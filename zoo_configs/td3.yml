# TD3 for seed 004 (one P3-DX avoiding obstacles), in the RL Zoo format. The seed
# gives actor and critic MLPs of 200 and 100 ReLU units trained with Adam (SB3's
# defaults for activation and optimiser); the rest are RL Zoo-like settings for small
# continuous-control tasks, with 4 envs and 2 gradient steps per 4 env steps (half an
# update per step: SB3's per-update overhead is about 5 ms on this CPU). The entry keyed
# `swarmzoo/ObstacleAvoidance-v0` is what the real RL Zoo reads:
#   python -m rl_zoo3.train --algo td3 --env swarmzoo/ObstacleAvoidance-v0 \
#       --gym-packages envs -conf zoo_configs/td3.yml

oa_td3_fixed: &oa_td3            # the seed's 15 start/goal pairs
  env: swarmzoo/ObstacleAvoidance-v0
  env_kwargs: {pairs: fixed}
  n_timesteps: !!float 2e5
  policy: MlpPolicy
  n_envs: 4
  learning_rate: !!float 1e-3
  buffer_size: 300000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 2
  noise_type: normal
  noise_std: 0.2
  policy_kwargs: "dict(net_arch=[200, 100])"

oa_td3_random:                    # a start and a goal drawn anywhere free, every episode
  <<: *oa_td3
  env_kwargs: {pairs: random}

swarmzoo/ObstacleAvoidance-v0:     # the RL Zoo's own key: the same as oa_td3_fixed
  n_timesteps: !!float 2e5
  policy: MlpPolicy
  n_envs: 4
  learning_rate: !!float 1e-3
  buffer_size: 300000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 2
  noise_type: normal
  noise_std: 0.2
  policy_kwargs: "dict(net_arch=[200, 100])"

# TD3 + HER on the goal variant (sparse reward 0 / -1; a collision costs 50, see
# envs/obstacle_avoidance.py). copy_info_dict hands each stored step's info (its
# collision flag) to compute_reward when HER relabels it.
oa_td3_her_fixed: &oa_td3_her
  <<: *oa_td3
  env: swarmzoo/ObstacleAvoidanceGoal-v0
  env_kwargs: {pairs: fixed}
  policy: MultiInputPolicy
  gamma: 0.98
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(n_sampled_goal=4, goal_selection_strategy='future', copy_info_dict=True)"

oa_td3_her_random:
  <<: *oa_td3_her
  env_kwargs: {pairs: random}

# oa_td3_her_fixed with one change (issue 18): a collision stops the robot instead of ending
# the episode (the env's collision='stop', beyond the paper; each hit still pays 50), so an
# early crash no longer ends the costs, and the episode runs on to the goal or the timeout.
oa_td3_her_fixed_stop:
  <<: *oa_td3_her
  env_kwargs: {pairs: fixed, collision: stop}

# oa_td3_her_fixed with one change (issue 18): each relabelled transition's done flag taken from
# the env's compute_terminated (experiments/algos/her.py, TerminalHerReplayBuffer), where SB3's
# HerReplayBuffer keeps the stored flag and bootstraps past a relabelled goal that was reached
# (DLR-RM/stable-baselines3#627); the shipped oa_td3_her_* rows keep SB3's buffer they trained with.
# Result (seed 0, 735 s): no arrival; collisions end 81.6% of the test episodes.
oa_td3_her_fixed_terminal:
  <<: *oa_td3_her
  replay_buffer_class: TerminalHerReplayBuffer

# oa_td3_her_random with one change (issue 18): the goal's distance and bearing in the robot
# frame, computed inside the network from the Dict observation, so after HER relabels the goal
# (experiments/policies/goal_frame.py); the room-frame position and goal in metres leave the
# rotation into the robot's frame to be learned, where v0 hands TD3 the bearing.
oa_td3_her_random_frame:
  <<: *oa_td3_her
  env_kwargs: {pairs: random}
  policy_kwargs: "dict(net_arch=[200, 100], features_extractor_class=GoalFrameExtractor)"

# Issue 18's three findings on TD3+HER together, on random pairs (a recipe, not one change;
# oa_td3_her_fixed_terminal and oa_td3_her_random_frame above change one each, the first never
# arriving alone, and the discount has no one-change row): relabelled transitions ending at their new goal
# (TerminalHerReplayBuffer), the goal's distance and bearing in the robot frame
# (GoalFrameExtractor), and a discount of 0.99 (about 100 steps, 5 s: most pairs' straight
# paths fit) with the collision costing 150, above never arriving's 1 / (1 - gamma) = 100,
# so that a crash is worse than the timeout where at 0.98 and 50 the two cost the same.
oa_td3_her_random_recipe: &oa_td3_her_recipe
  <<: *oa_td3_her
  env_kwargs: {pairs: random, c_collision: 150.0}
  gamma: 0.99
  replay_buffer_class: TerminalHerReplayBuffer
  policy_kwargs: "dict(net_arch=[200, 100], features_extractor_class=GoalFrameExtractor)"

# oa_td3_her_random_recipe with one change (issue 18): 2.5 times the budget, 5e5 agent-steps;
# the recipe's training success was still rising at 2e5 (results/tables/seed004_obstacle_avoidance_beyond.md).
# Result (seeds 0 / 1 / 2, 2113-2189 s): 97.0 / 81.0 / 92.6% of the random pairs, 97.8 / 84.2 /
# 91.2% of the fixed ones (results/tables/seed004_obstacle_avoidance_beyond.md).
oa_td3_her_random_recipe_long:
  <<: *oa_td3_her_recipe
  n_timesteps: !!float 5e5

# Seed 000, beyond the slides: TD3 in DDPG's setting (random targets in advance).
idrl_td3_small:
  env: idrl_navigation_v0
  env_kwargs: {obstacle_size: "1-2", target_assignment: random}
  n_timesteps: !!float 5e5        # a third of the core rows' budget, to fit the session
  policy: MlpPolicy
  n_envs: 4
  learning_rate: !!float 1e-3
  buffer_size: 300000
  learning_starts: 10000
  batch_size: 256
  gamma: 0.99
  tau: 0.005
  train_freq: 1
  gradient_steps: 2
  noise_type: normal
  noise_std: 0.2
  policy_kwargs: "dict(net_arch=[64, 64])"
