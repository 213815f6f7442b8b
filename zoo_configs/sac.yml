# SB3's SAC with HerReplayBuffer on seed 004's goal variant (issue 18), the peer of
# zoo_configs/tqc.yml with the same settings (TQC is SAC with a distributional critic that
# drops the top quantiles): the RL Zoo's goal-conditioned recipe beside DDPG+HER.
# The buffer is HerReplayBuffer with each relabelled transition's done flag recomputed
# by the env's compute_terminated (experiments/algos/her.py; SB3 keeps the stored flag).

# Result (seed 0, stopped by hand at 103k of 2e5 agent-steps, 2756 s on loaded cores): no
# arrival. Training episodes grow from 38 to 358 steps (of 400: it learns not to crash) and
# training success stays 0; at 100k its evaluation plays 20 episodes of 389 steps on average,
# none arriving. The discount, 0.95 (about 20 steps at 0.05 s a step), is far shorter than
# most pairs' straight paths (issue 18: 88% need more than 50 steps), so Q is flat in the
# distance of a far goal: the next try is a higher gamma with the collision penalty rescaled.
oa_sac_her_fixed: &oa_sac_her
  env: swarmzoo/ObstacleAvoidanceGoal-v0
  env_kwargs: {pairs: fixed}
  n_timesteps: !!float 2e5
  policy: MultiInputPolicy
  n_envs: 4
  learning_rate: !!float 1e-3
  buffer_size: 300000
  learning_starts: 5000
  batch_size: 256
  gamma: 0.95
  tau: 0.05
  train_freq: 1
  gradient_steps: 2
  replay_buffer_class: TerminalHerReplayBuffer
  replay_buffer_kwargs: "dict(n_sampled_goal=4, goal_selection_strategy='future', copy_info_dict=True)"
  policy_kwargs: "dict(net_arch=[256, 256])"

oa_sac_her_random:
  <<: *oa_sac_her
  env_kwargs: {pairs: random}

# The next try (one change): the discount 0.98, whose horizon of about 50 steps (2.5 s) is
# what the env's default collision cost of 50 is scaled to (1 / (1 - gamma): crashing costs
# what never arriving costs; envs/obstacle_avoidance.py). Result (seed 0, a chunk of 1e5
# agent-steps, 2685 s beside four trainings, -n 100000 --eval-freq 20000): no better. Its
# evaluations at 20k-100k (20 episodes each) arrive in 0 episodes, their mean length 362,
# 184, 224, 152, 321 steps; training success at most 1% over any 100 episodes, episodes 106
# to 173 steps on average by fifths (it crashes sooner than gamma 0.95's run at 100k). Not
# shipped; the HER targets stay unmet for SAC.
oa_sac_her_fixed_g98:
  <<: *oa_sac_her
  gamma: 0.98

# The TD3+HER recipe's three findings on SAC (issue 18; zoo_configs/td3.yml's
# oa_td3_her_random_recipe_long, 90.2% of the random pairs pooled over 3 seeds), with SAC's
# own settings above: relabelled transitions ending at their new goal (TerminalHerReplayBuffer,
# already SAC's), the goal's distance and bearing in the robot frame (GoalFrameExtractor), a
# discount of 0.99 with the collision costing 150 (above never arriving's 1 / (1 - gamma) =
# 100), and the recipe's 5e5 agent-steps on random pairs.
# Result (seed 0, 8674 s beside other trainings): 97.8% of the random pairs (collisions 1.0%)
# and 100% of the fixed ones, 500 test episodes each (results/tables/seed004_obstacle_avoidance_beyond.md).
# Training seed 1 (--seed 1) in two chunks: stopped at 267,656 agent-steps (3647 s beside one
# other training; 82.8% of 500 random pairs there), then resumed with -i and its replay buffer
# for the rest (2824 s): 92.0% of the random pairs and 91.6% of the fixed ones, 500 test
# episodes each; seeds 0 and 1 pooled meet both HER targets (seed004_obstacle_avoidance_beyond's
# claims). Seed 2 (session 31; 265k agent-steps in 4459 s, the rest resumed with -i in 4219 s):
# 92.0% of the random pairs, 73.6% of the fixed; the three seeds pooled meet both targets.
oa_sac_her_random_recipe_long:
  <<: *oa_sac_her
  env_kwargs: {pairs: random, c_collision: 150.0}
  n_timesteps: !!float 5e5
  gamma: 0.99
  policy_kwargs: "dict(net_arch=[256, 256], features_extractor_class=GoalFrameExtractor)"
