# sb3-contrib's TQC with SB3's HerReplayBuffer on seed 004's goal variant (issue 18): the
# RL Zoo's recipe for goal-conditioned tasks (its parking-v0 entry: MultiInputPolicy, the
# `future` strategy, 4 sampled goals, gamma 0.95, tau 0.05, lr 1e-3, 2 critics), with
# networks of 256-256 and batch 256 instead of its 512-512-512 and 1024 (2 CPU cores), and
# the budget of the DDPG+HER rows (zoo_configs/ddpg.yml), 2e5 steps.
# The buffer is HerReplayBuffer with each relabelled transition's done flag recomputed
# by the env's compute_terminated (experiments/algos/her.py; SB3 keeps the stored flag).
# Cost, measured (a 3000-step profile on 2 loaded cores, five trainings at once): 96 ms a
# gradient step (backward 38%, the quantile Huber loss 13%, HER's info deepcopy 6%), so the
# 1e5 gradient steps of 2e5 agent-steps take hours here; untrained (SAC's peer row first).
# Since session 27 `tqc` is sb3-contrib's TQC with our quantile loss of equal bits
# (experiments/algos/quantile_loss.py): 100 gradient steps of oa_tqc_her_random_recipe_300k
# took 62-77 ms a step against sb3-contrib's 81-110 ms, interleaved, beside two trainings.

oa_tqc_her_fixed: &oa_tqc_her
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
  policy_kwargs: "dict(net_arch=[256, 256], n_critics=2)"

oa_tqc_her_random:
  <<: *oa_tqc_her
  env_kwargs: {pairs: random}

# A collision that stops the robot instead of ending the episode (the env's collision='stop',
# beyond the paper): with collision='end' and the penalty of 50 (= 1 / (1 - gamma) at 0.98),
# crashing is worth what never arriving is, so ending an episode early costs nothing; under
# 'stop' the episode runs on from where the robot was, every hit paying 50.
oa_tqc_her_fixed_stop:
  <<: *oa_tqc_her
  env_kwargs: {pairs: fixed, collision: stop}

oa_tqc_her_random_stop:
  <<: *oa_tqc_her
  env_kwargs: {pairs: random, collision: stop}

# The TD3+HER recipe's three findings on TQC (issue 18; zoo_configs/td3.yml's
# oa_td3_her_random_recipe_long, 90.2% of the random pairs pooled over 3 seeds), as SAC's
# oa_sac_her_random_recipe_long: relabelled transitions ending at their new goal (already
# TQC's buffer above), the goal's distance and bearing in the robot frame (GoalFrameExtractor),
# a discount of 0.99 with the collision costing 150 (above never arriving's 100), 5e5
# agent-steps on random pairs. One gradient step per env step of the 4 copies (half the rows
# above). Trained in three chunks with --max-wall-time, each resumed with -i and its replay buffer:
#   python -m experiments.train --algo tqc --env oa_tqc_her_random_recipe_long -f logs --seed 0 --save-freq 100000 --max-wall-time 1700
#   python -m experiments.train ... -i logs/tqc/oa_tqc_her_random_recipe_long_1/oa_tqc_her_random_recipe_long.zip -n 252704
#   python -m experiments.train ... -i logs/tqc/oa_tqc_her_random_recipe_long_2/oa_tqc_her_random_recipe_long.zip -n 42212
# Result (seed 0, 4238 s in all): 83.2% of the random pairs and 80.2% of the fixed ones, 500
# test episodes each (results/tables/seed004_obstacle_avoidance_beyond.md).
oa_tqc_her_random_recipe_long: &oa_tqc_her_recipe
  <<: *oa_tqc_her
  env_kwargs: {pairs: random, c_collision: 150.0}
  n_timesteps: !!float 5e5
  gamma: 0.99
  gradient_steps: 1
  policy_kwargs: "dict(net_arch=[256, 256], n_critics=2, features_extractor_class=GoalFrameExtractor)"

# oa_tqc_her_random_recipe_long within a session (session 23): 3e5 agent-steps, 7.5e4 gradient
# steps (SAC's recipe row had 0.89 training success at that many updates).
# Result (seed 0, 6018 s beside three trainings): 81.4% of the random pairs (collisions 18.2%)
# and 89.6% of the fixed ones, 500 test episodes each (results/tables/seed004_obstacle_avoidance_beyond.md).
oa_tqc_her_random_recipe_300k:
  <<: *oa_tqc_her_recipe
  n_timesteps: !!float 3e5
