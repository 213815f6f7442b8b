# DDPG for seed 004 (one P3-DX avoiding obstacles), in the RL Zoo format. The seed
# gives actor and critic MLPs of 200 and 100 ReLU units trained with Adam (SB3's
# defaults for activation and optimiser); the rest are RL Zoo-like settings for small
# continuous-control tasks, with 4 envs and 2 gradient steps per 4 env steps (half an
# update per step: SB3's per-update overhead is about 5 ms on this CPU). The entry keyed
# `swarmzoo/ObstacleAvoidance-v0` is what the real RL Zoo reads:
#   python -m rl_zoo3.train --algo ddpg --env swarmzoo/ObstacleAvoidance-v0 \
#       --gym-packages envs -conf zoo_configs/ddpg.yml

oa_ddpg_fixed: &oa_ddpg            # the seed's 15 start/goal pairs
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

oa_ddpg_random:                    # a start and a goal drawn anywhere free, every episode
  <<: *oa_ddpg
  env_kwargs: {pairs: random}

oa_ddpg_fixed_slow:                # beyond the paper: DDPG's own actor rate (Lillicrap et
  <<: *oa_ddpg                     # al.: 1e-4) for actor and critic, 50% more steps; the
  learning_rate: !!float 1e-4      # 1e-3 run parks near the goal in half its episodes
  n_timesteps: !!float 3e5

# Beyond the paper (issue 18): arriving worth about what the approach pays. Eq. 8 leaves
# r_goal to us; at 1 it is a hundredth of an episode's progress term (v cos(theta) a step,
# about 100 an episode), and the 1e-3 run's timeouts park within 0.6 m of the goal (all 19
# of 40 probed; median 0.34 m against d_th 0.25 m). One change against oa_ddpg_fixed.
oa_ddpg_fixed_goal100:
  <<: *oa_ddpg
  env_kwargs: {pairs: fixed, r_goal: 100.0}

# oa_ddpg_fixed with one change (issue 18): 5x the budget, 1e6 agent-steps (the paper trained
# 75,000 episodes; ours 2e5 steps, about 1,000 episodes of at most 400 steps).
oa_ddpg_fixed_long:
  <<: *oa_ddpg
  n_timesteps: !!float 1e6

# oa_ddpg_fixed with one change (issue 18): DDPG's own two rates (Lillicrap et al. 2016,
# Experiment details), the actor 1e-4 and the critic 1e-3 (qf_learning_rate, SBX's name: SB3
# trains both at learning_rate, DLR-RM/stable-baselines3#338; experiments/algos/ddpg.py).
oa_ddpg_fixed_two_rates:
  <<: *oa_ddpg
  learning_rate: !!float 1e-4
  qf_learning_rate: !!float 1e-3

swarmzoo/ObstacleAvoidance-v0:     # the RL Zoo's own key: the same as oa_ddpg_fixed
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

# DDPG + HER on the goal variant (sparse reward 0 / -1; a collision costs 50, see
# envs/obstacle_avoidance.py). copy_info_dict hands each stored step's info (its
# collision flag) to compute_reward when HER relabels it.
oa_ddpg_her_fixed: &oa_ddpg_her
  <<: *oa_ddpg
  env: swarmzoo/ObstacleAvoidanceGoal-v0
  env_kwargs: {pairs: fixed}
  policy: MultiInputPolicy
  gamma: 0.98
  replay_buffer_class: HerReplayBuffer
  replay_buffer_kwargs: "dict(n_sampled_goal=4, goal_selection_strategy='future', copy_info_dict=True)"

oa_ddpg_her_random:
  <<: *oa_ddpg_her
  env_kwargs: {pairs: random}

# Seed 000's DDPG baseline: parameter-shared, each robot given a random target in advance
# (target_assignment: random) and learning only to steer; networks and budget as IDRL's.
idrl_ddpg_small: &idrl_ddpg
  env: idrl_navigation_v0
  env_kwargs: {obstacle_size: "1-2", target_assignment: random}
  n_timesteps: !!float 1.5e6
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

idrl_ddpg_large:
  <<: *idrl_ddpg
  env_kwargs: {obstacle_size: "3-4", target_assignment: random}

# The same DDPG under the per-robot reading of the slides' objective (issue 16): a robot's
# own episode, and its time cost, ends when it reaches its target (the env's
# episode_end: robot), so arriving early pays the robot itself; today's reading (team)
# pays nothing for a target until the last one is reached (C1).
idrl_ddpg_small_robot: &idrl_ddpg_robot
  <<: *idrl_ddpg
  env_kwargs: {obstacle_size: "1-2", target_assignment: random, episode_end: robot}

idrl_ddpg_large_robot:
  <<: *idrl_ddpg_robot
  env_kwargs: {obstacle_size: "3-4", target_assignment: random, episode_end: robot}

# idrl_ddpg_* with one change (issue 16, beyond the slides): potential-based shaping of each
# robot's reward by its distance to its target (the env's shaping, Phi minus the distance in
# steps at 1 m/s, learned at the shaping's gamma): driving straight at the target earns 0.99
# a step more than standing still, against the -1 time cost. Under warm-up's random steering robots reach 0.125
# targets an episode and never see C1, so the slides' reward alone gives the flat learner
# nothing to climb; shaping leaves the slides' optimal policies unchanged.
idrl_ddpg_small_shaped: &idrl_ddpg_shaped
  <<: *idrl_ddpg
  env_kwargs: {obstacle_size: "1-2", target_assignment: random, shaping: 1.0, shaping_gamma: 0.99}
  n_timesteps: !!float 6e5

idrl_ddpg_large_shaped:
  <<: *idrl_ddpg_shaped
  env_kwargs: {obstacle_size: "3-4", target_assignment: random, shaping: 1.0, shaping_gamma: 0.99}
