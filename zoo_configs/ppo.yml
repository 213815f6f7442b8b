# PPO experiments in the RL Zoo format; `env` names the environment of an entry not
# keyed by an env id, `env_kwargs` its arguments. Shared settings are written once,
# as YAML anchors (`&name`) merged into entries (`<<: *name`).
#
# Seed 001 (the thesis's Table 5.1: lr 3e-4, gamma 0.99, GAE 0.95, clip 0.2,
# c1 = vf_coef 0.5; 20 envs per update). The thesis does not give n_steps, batch
# size, epochs or the entropy bonus: n_steps 128 is its 126-step epoch, the rest are
# SB3 / RL Zoo defaults for PPO. The shipped agents train with distance_reward:
# progress. Eq. 4.5 as printed pays r_dist_max (d0 - d) / d0 at every step, so
# circling just outside the goal pays more than arriving (+2, then nothing): agents
# trained with it time out instead of arriving (the *_printed experiments).

nav_circle3_fig6_1: &thesis_ppo   # Table 6.2: three circle robots, Fig. 6.1 map
  env: multi_robot_navigation_v0
  env_kwargs: {map_name: fig6_1, distance_reward: progress}
  n_timesteps: !!float 3e6
  policy: MlpPolicy
  n_envs: 20
  n_steps: 128
  batch_size: 960
  n_epochs: 10
  learning_rate: !!float 3e-4
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  vf_coef: 0.5
  ent_coef: 0.01
  policy_kwargs: "dict(features_extractor_class=LaserCNN, net_arch=[], share_features_extractor=True)"

nav_circle1_empty:                # Fig. 6.4: one circle robot, no obstacles
  <<: *thesis_ppo
  env_kwargs: {map_name: empty, distance_reward: progress}
  n_timesteps: !!float 3e5
  batch_size: 640

nav_circle4_difficult: &difficult   # Fig. 6.6: four circle robots, narrow passages, 256 steps
  <<: *thesis_ppo
  env_kwargs: {map_name: difficult, distance_reward: progress}
  n_timesteps: !!float 5e6
  n_steps: 256
  batch_size: 1280

# A start curriculum for Fig. 6.6 (issue 18), its first stage: nav_circle4_difficult drives each
# robot straight at its goal and never finds the passages, though going round pays more (make
# passages). Here every robot starts anywhere free in the arena (the env's random_starts), so
# that routes through a passage begin next to one. Result (seed 0, 2591 s beside three
# trainings): training success 0.24 at 3M, about the share of robots whose goal is in the room
# they start in; tested from the thesis's corners, 25.1% on 1000 episodes (results/tables/fig_6_6_beyond.md), the
# baseline's 25.0%. The second stage (resuming from the corners) was not run: a first stage
# that learnt no passage leaves it nothing to carry over.
nav_circle4_difficult_random_starts:
  <<: *difficult
  env_kwargs: {map_name: difficult, distance_reward: progress, random_starts: true}
  n_timesteps: !!float 3e6

nav_car1_corridor:                # Table 6.3: one car-like robot, corridor of Fig. 6.7
  <<: *thesis_ppo
  env_kwargs: {map_name: corridor, distance_reward: progress}
  n_timesteps: !!float 6e5
  batch_size: 640

nav_car2_random:                  # Table 6.4: two car-like robots, random maps of Fig. 6.9
  <<: *thesis_ppo
  env_kwargs: {map_name: car2_random, distance_reward: progress}
  batch_size: 640

# Table 6.4, our best try: the cars see each other (make visibility) yet collide, the
# penalty of Table 6.1 (1.5) being small beside the progress reward; resumed from the
# 6M agent nav_car2_random_2 with a robot-robot penalty of 10 for 3M agent-steps more:
#   make train EXP=nav_car2_random_penalty ARGS="-i results/trained_agents/ppo/nav_car2_random_2/nav_car2_random.zip"
nav_car2_random_penalty:
  <<: *thesis_ppo
  env_kwargs: {map_name: car2_random, distance_reward: progress, c_agent: 10.0}
  n_timesteps: !!float 3e6
  batch_size: 640

# Table 6.4, the next try: with the robot-robot penalty at 10 the cars stopped hitting
# each other (2.7%) but hit walls (26%); the wall penalty raised to 10 as well, resumed
# from nav_car2_random_penalty_1 (9M agent-steps in all) for 3M more:
#   make train EXP=nav_car2_random_penalties ARGS="-i results/trained_agents/ppo/nav_car2_random_penalty_1/nav_car2_random_penalty.zip"
nav_car2_random_penalties:
  <<: *thesis_ppo
  env_kwargs: {map_name: car2_random, distance_reward: progress, c_agent: 10.0, c_world: 10.0}
  n_timesteps: !!float 3e6
  batch_size: 640

# Table 6.2, a try for the 90% target: the Optuna weights (results/optuna/
# nav_circle3_fig6_1_rewards_best.yml) have a laser penalty l_neg of 1.93, ten times
# Table 6.1's 0.2; their timeouts are the robot whose straight path crosses the others',
# driving round the pack (make time-loss). The same weights with l_neg back at Table 6.1's
# 0.2, resumed from the 9.8M tuned agent for 3M agent-steps:
#   make train EXP=nav_circle3_fig6_1_tuned_near ARGS="-i results/trained_agents/ppo/nav_circle3_fig6_1_tuned_2/nav_circle3_fig6_1_tuned.zip"
nav_circle3_fig6_1_tuned_near:
  <<: *thesis_ppo
  env_kwargs: &tuned_near_weights
    map_name: fig6_1
    distance_reward: progress
    r_goal: 2.064647181332226        # the Optuna study's best trial, as in its _best.yml
    c_world: 0.22766130660474146
    c_agent: 0.1049321626862791
    r_dir_max: 0.23578241082845536
    r_dist_max: 0.2773764343841548
    l_neg: 0.2                       # Table 6.1 (the study's best: 1.9335908272213316)

# The next tries, each resumed from nav_circle3_fig6_1_tuned_near_1 (12.8M) for 3M more,
# beside nav_circle3_fig6_1_tuned_near_2 (the same, l_neg 0.2):
#   make train EXP=nav_circle3_fig6_1_tuned_<name> ARGS="-i results/trained_agents/ppo/nav_circle3_fig6_1_tuned_near_1/nav_circle3_fig6_1_tuned_near.zip"
nav_circle3_fig6_1_tuned_nolaser:  # no laser penalty at all
  <<: *thesis_ppo
  env_kwargs: {<<: *tuned_near_weights, l_neg: 0.0}

nav_circle3_fig6_1_tuned_heading:  # Table 6.1's laser penalty and direction reward (eq. 4.4)
  <<: *thesis_ppo
  env_kwargs: {<<: *tuned_near_weights, r_dir_max: 1.0}

# Issue 18, a try for the 90% target without memory: the step limit made part of the task
# (the env's timeout='terminate': arriving within the 126 steps is what pays) and the clock
# observed (observe_time: the share of steps left, so the feed-forward policy's state stays
# Markov; Pardo et al. 2018). The failures it aims at are timeouts of the robot whose path
# crosses both others'. Trained from scratch with nav_circle3_fig6_1_tuned_near's weights
# (l_neg 0.2) for the thesis's budget, 9.8M agent-steps (first started for 12.8M and stopped
# at 9.8M: seed 0 trained in three chunks resumed with -i, sessions 26-27):
#   python -m experiments.train --algo ppo --env nav_circle3_fig6_1_tuned_near_clock -f logs --seed 0
nav_circle3_fig6_1_tuned_near_clock:
  <<: *thesis_ppo
  env_kwargs: {<<: *tuned_near_weights, timeout: terminate, observe_time: true}
  n_timesteps: 9830400

# Table 6.4, two more tries from nav_car2_random_penalty_1 (9M), 3M more each. With the
# robot-robot penalty at 10, the cars that time out stand still 41% of their steps
# (make time-loss), and a quarter of the cars hit walls: a larger laser
# penalty (eq. 4.3) to keep them off walls, or a larger distance reward (eq. 4.5) so that
# standing forgoes more:
#   make train EXP=nav_car2_random_<name> ARGS="-i results/trained_agents/ppo/nav_car2_random_penalty_1/nav_car2_random_penalty.zip"
nav_car2_random_clearance:
  <<: *thesis_ppo
  env_kwargs: {map_name: car2_random, distance_reward: progress, c_agent: 10.0, l_neg: 1.0}
  n_timesteps: !!float 3e6
  batch_size: 640

# A longer budget for this row (issue 18), resumed from its 12M agent with the same settings:
#   python -m experiments.train --algo ppo --env nav_car2_random_progress -f logs --seed 0 -n 6000000 -i results/trained_agents/ppo/nav_car2_random_progress_1/nav_car2_random_progress.zip --save-freq 1000000
# stopped at 15M (about 2000 s beside one other training). Success on 200 test episodes
# (python -m experiments.evaluate ... --n-episodes 200), the checkpoints: 12M (shipped) 51.75%,
# 13M 45.5%, 14M 52.25%, 15M 46.5%. It wanders within the 200 episodes' interval (about
# +-6%) and does not climb; not shipped.
nav_car2_random_progress:
  <<: *thesis_ppo
  env_kwargs: {map_name: car2_random, distance_reward: progress, c_agent: 10.0, r_dist_max: 2.0}
  n_timesteps: !!float 3e6
  batch_size: 640

# Issue 18, the time-aware recipe of nav_circle3_fig6_1_tuned_near_clock on the 2 cars, with
# the robot-robot penalty of 10 of the best feed-forward car row (nav_car2_random_penalty).
# Why: by crossings (300 test episodes), that row's cars whose straight path crosses the
# other's succeed in 18.7% and time out in 32.3%, standing still where nothing forces them
# to (a truncated timeout is bootstrapped, so standing is free); the cars that do not cross
# succeed in 80.1%. From scratch, 6M agent-steps (nav_car2_random's budget), seed 0:
#   python -m experiments.train --algo ppo --env nav_car2_random_penalty_clock -f logs --seed 0
# Result (seed 0, 3267 s beside one other training): 39.7% of the 1000 test episodes' cars
# succeed, timeouts 32.2%: below nav_car2_random at the same 6M (43.9%); the time-aware
# cars still stand, now about 4 m from their goal (results/tables/time_loss_nav_car2_random_penalty_clock.md).
nav_car2_random_penalty_clock:
  <<: *thesis_ppo
  env_kwargs:
    {map_name: car2_random, distance_reward: progress, c_agent: 10.0, timeout: terminate, observe_time: true}
  n_timesteps: !!float 6e6
  batch_size: 640

# Issue 18, the 2 cars with their index observed (observe_index): by crossings (make
# time-loss), the cars whose straight path crosses the other's succeed in 20% and hit a wall
# in 43% (nav_car2_random_penalty; 80% success without a crossing). The two cars run one
# shared policy and see each other alike, so both swerve; with its one-hot index a car can
# learn a rule such as "car_1 yields". One change against nav_car2_random (Table 6.1
# weights, 6M agent-steps, 43.85%): the index. From scratch, seed 0:
#   python -m experiments.train --algo ppo --env nav_car2_random_index -f logs --seed 0
# Result (training seeds 0 and 1, 2988 s and 2831 s beside one other training): 45.0% and
# 39.8% of the 1000 test episodes' cars succeed, pooled 42.4%, against 43.9% without the
# index: sooner (3M: 37.0% and 42.3% of 200 test episodes against 26.0%) but no higher; the
# crossing cars still hit each other (67.7%, make time-loss). seed001_memory's last rows.
nav_car2_random_index:
  <<: *thesis_ppo
  env_kwargs: {map_name: car2_random, distance_reward: progress, observe_index: true}
  n_timesteps: !!float 6e6
  batch_size: 640

# The index with the robot-robot penalty of the best car rows (c_agent 10): with Table 6.1's
# 1.5 neither car has reason to give way, so the index taught no yielding. One change
# against nav_car2_random_index (6M agent-steps from scratch): the penalty. Seed 0:
#   python -m experiments.train --algo ppo --env nav_car2_random_index_penalty -f logs --seed 0
# Result (seed 0, 3876 s beside two other trainings): 54.2% of the 1000 test episodes' cars
# succeed (3M: 44.25% of 200), the best car row so far, against 45.0% / 39.8% for the index
# with Table 6.1's penalty; the crossing cars succeed in 36.9% (12.1%) and the cars now time
# out instead (31.1%), standing 43% of their steps (make time-loss). With the indices shifted
# 220 successes of 400 cars fall to 87 (make index-swap). seed001_memory's rows.
# Seed 0 continued 3M more with the same settings (2880 s beside two other trainings):
#   python -m experiments.train --algo ppo --env nav_car2_random_index_penalty -f logs --seed 0 -n 3000000 -i logs/ppo/nav_car2_random_index_penalty_1/nav_car2_random_index_penalty.zip --save-freq 1000000
#   python -m experiments.select_checkpoint --algo ppo --env nav_car2_random_index_penalty --run logs/ppo/nav_car2_random_index_penalty_3 --n-episodes 200 --last 3
# Its checkpoints on 200 validation episodes (training seed + 10000): 7M 66.25%, 8M 52.0%,
# 9M 40.25%: the standing grows (test timeouts 22.9% at 7M, 47.2% at 9M). The 7M checkpoint,
# chosen so, succeeds in 63.0% [60.7%, 65.2%] of the 1000 test episodes' cars (the final 9M
# model 36.65%); shipped as nav_car2_random_index_penalty_continued_1 (best_model.zip).
# Seed 2 (session 33), 6M agent-steps from scratch as seeds 0 and 1 (3045 s beside other work):
#   python -m experiments.train --algo ppo --env nav_car2_random_index_penalty -f logs --seed 2 --save-freq 1000000
# 46.55% of the 1000 test episodes' cars (wall hits 41.6%); shipped as nav_car2_random_index_penalty_3.
# Continued 3M more as seeds 0 and 1 (1449 s; -n 3000000 -i logs/ppo/nav_car2_random_index_penalty_5/...
# --save-freq 1000000): checkpoints 34.0 / 46.25 / 42.0% at 7-9M (make select-checkpoint); the 8M one
# succeeds in 44.85% of the 1000 test episodes' cars; shipped as nav_car2_random_index_penalty_continued_3.
nav_car2_random_index_penalty:
  <<: *thesis_ppo
  env_kwargs: {map_name: car2_random, distance_reward: progress, observe_index: true, c_agent: 10.0}
  n_timesteps: !!float 6e6
  batch_size: 640

# The index given to the best car agent (nav_car2_random_progress_1, 12M agent-steps, 51.2%)
# by surgery (experiments/surgery.py: the index's weights start at zero, so it starts as that
# agent drives), its weights kept, 3M agent-steps more. One change against continuing that
# agent as it was (12M -> 15M: 51.75 / 45.5 / 52.25 / 46.5% at 12-15M, 200 test episodes):
#   python -m experiments.train --algo ppo --env nav_car2_random_index_best -f logs --seed 0 --surgery -i results/trained_agents/ppo/nav_car2_random_progress_1/nav_car2_random_progress.zip
# Result (seed 0, 2000 s beside two other trainings): 38.3% of the 1000 test episodes' cars
# succeed, against 46.65% for the same 3M without the index (that run's 15M checkpoint,
# python -m experiments.evaluate ... --n-episodes 1000); the cars now rarely hit each other
# (1.5% against 11.55%): car_0 yields, and where it stands it does not restart (timeouts 21.4%;
# car_0 times out in 35.5% of the first 200 test episodes, car_1 in 13.5%: make index-swap).
nav_car2_random_index_best:
  <<: *thesis_ppo
  env_kwargs:
    {map_name: car2_random, distance_reward: progress, c_agent: 10.0, r_dist_max: 2.0, observe_index: true}
  n_timesteps: !!float 3e6
  batch_size: 640

nav_circle3_fig6_1_printed:       # Table 6.2 with eq. 4.5 as printed
  <<: *thesis_ppo
  env_kwargs: {map_name: fig6_1, distance_reward: per_step}
  n_timesteps: !!float 6e5

nav_circle1_empty_printed:        # Fig. 6.4 with eq. 4.5 as printed
  <<: *thesis_ppo
  env_kwargs: {map_name: empty, distance_reward: per_step}
  n_timesteps: !!float 3e5
  batch_size: 640

# Seed 004, beyond the paper: continuous PPO for comparison with DDPG (RL Zoo-like
# settings for small continuous-control tasks; actor and critic MLPs 200-100 as the
# seed's DDPG networks).
oa_ppo_fixed: &oa_ppo
  env: swarmzoo/ObstacleAvoidance-v0
  env_kwargs: {pairs: fixed}
  n_timesteps: !!float 1e6
  policy: MlpPolicy
  n_envs: 8
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  learning_rate: !!float 3e-4
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=dict(pi=[200, 100], vf=[200, 100]), log_std_init=-0.5)"

oa_ppo_random:
  <<: *oa_ppo
  env_kwargs: {pairs: random}

# Seed 003: PPO with a CNN and parameter sharing on the 20 x 20 coverage grid. The seed
# gives the horizon (128), the minibatch (64), clip 0.2 and gamma 0.99, and 1500 training
# episodes of 500 steps: 750k env steps, 2.25M agent-steps for three robots. The rest
# are SB3 defaults (lr 3e-4, GAE 0.95) with 4 epochs (not 10: a CPU budget) and a small
# entropy bonus.
cov_fig4: &coverage
  env: swarm_coverage_v0
  env_kwargs: {map_name: fig4, view: absolute}
  n_timesteps: !!float 2.25e6
  policy: MlpPolicy
  n_envs: 8
  n_steps: 128
  batch_size: 64
  n_epochs: 4
  learning_rate: !!float 3e-4
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.01
  policy_kwargs: "dict(features_extractor_class=GridCNN, net_arch=[])"

cov_random:                       # beyond the paper: a new random map every episode
  <<: *coverage
  env_kwargs: {map_name: random, view: absolute}

# Beyond the paper (issue 17): the egocentric view (envs/swarm_coverage.py, view) and a
# network without a weight tied to a place of the map (experiments/policies: EgoGridCNN).
# A 25 x 25 window (+-12 cells: from the grid's centre it sees the whole 20 x 20 grid): by
# hand, beside two trainings, the env's default 39 x 39 window (the whole grid from every
# cell) took 2.8x cov_fig4's time for 12,288 agent-steps. At 25, by hand on an idle machine,
# one after the other: 12,288 agent-steps at 321 agent-steps/s against cov_fig4's 433
# (1.35x). The shipped runs' 137 against 35 min (273 against 1,076 agent-steps/s) were
# three days apart, the first beside two other trainings; make bench measures the ratio.
cov_fig4_ego:                     # the paper's recipe: one map, 1500 episodes
  <<: *coverage
  env_kwargs: {map_name: fig4, view: egocentric, view_size: 25}
  policy_kwargs: "dict(features_extractor_class=EgoGridCNN, net_arch=[])"

# cov_fig4_ego with one change (issue 17): EgoGridCNN's `directions`, the last feature map
# pooled over each half of the window beyond the robot's row and column. Why (make
# coverage-diagnosis COV_EXP=cov_fig4_ego): cov_fig4_ego never completes a map; its last
# 121-221 of 500 steps cover no new cell, 25-43% of its moves then undo the one before, and
# the nearest uncovered cell is a median 2-9 cells away, in view (+-12) but beyond the
# centre read-out's reach (about +-6), where global pooling keeps no direction.
cov_fig4_ego_dir:
  <<: *coverage
  env_kwargs: {map_name: fig4, view: egocentric, view_size: 25}
  policy_kwargs: "dict(features_extractor_class=EgoGridCNN, features_extractor_kwargs=dict(directions=True), net_arch=[])"

# cov_fig4_ego with one change (issue 17's review: on the absolute view the value loss's
# gradient on the shared CNN was 23.3 against the policy's 3.1 on fig4, both clipped together
# to a norm of 0.5): the actor and the critic each with their own EgoGridCNN. Untrained.
cov_fig4_ego_split:
  <<: *coverage
  env_kwargs: {map_name: fig4, view: egocentric, view_size: 25}
  policy_kwargs: "dict(features_extractor_class=EgoGridCNN, net_arch=[], share_features_extractor=False)"

cov_random_ego:                   # a new random map every episode, a longer budget
  <<: *coverage
  env_kwargs: {map_name: random, view: egocentric, view_size: 25}
  n_timesteps: !!float 6e6
  policy_kwargs: "dict(features_extractor_class=EgoGridCNN, net_arch=[])"

# Seed 002, beyond the paper: PPO on the V layout, the robots sharing one policy; an MLP
# 64-128 like the DQN rows, the rest SB3's defaults with 4 env copies (16 robots).
ct_ppo_nonconvex: &ct_ppo
  env: collective_transport_v0
  env_kwargs: {layout: nonconvex}
  n_timesteps: !!float 5e5        # the DQN rows' budget (zoo_configs/dqn.yml)
  policy: MlpPolicy
  n_envs: 4
  n_steps: 512
  batch_size: 256
  n_epochs: 10
  learning_rate: !!float 3e-4
  gamma: 0.995
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.01
  policy_kwargs: "dict(net_arch=[64, 128])"

ct_ppo_msg_nonconvex:             # the same with the 4-symbol message (MultiDiscrete([9, 4])),
  <<: *ct_ppo                     # the transport experiment of experiments.rllib_train
  env_kwargs: {layout: nonconvex, comm: undirected}

# Seed 000, beyond the slides: PPO in DDPG's setting (random targets in advance).
idrl_ppo_small:
  env: idrl_navigation_v0
  env_kwargs: {obstacle_size: "1-2", target_assignment: random}
  n_timesteps: !!float 1.5e6
  policy: MlpPolicy
  n_envs: 8
  n_steps: 256
  batch_size: 256
  n_epochs: 10
  learning_rate: !!float 3e-4
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  policy_kwargs: "dict(net_arch=dict(pi=[64, 64], vf=[64, 64]), log_std_init=-0.5)"
