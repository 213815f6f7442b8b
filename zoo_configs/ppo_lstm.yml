# sb3-contrib's RecurrentPPO (the RL Zoo's ppo_lstm) for seed 001 (issue 18): a policy
# with memory of the other robots' motion. The thesis's PPO settings of zoo_configs/ppo.yml
# (20 env copies, 128 steps, lr 3e-4, gamma 0.99, GAE 0.95, clip 0.2), its LaserCNN in
# front of an LSTM of 128 cells (the RL Zoo's size), the actor and the critic each with
# their own LSTM (RecurrentPPO's default). Every evaluation path keeps each robot's LSTM
# state and resets it at that robot's episode start (experiments/policy_memory.py).
# Cost, measured (session 19: -n 23040 beside two other trainings on the 2 cores): 203
# agent-steps/s, against about 2000 for the feed-forward PPO of zoo_configs/ppo.yml, so the 6e6
# agent-steps below take about 8 h of one core: more than a session; untrained.
# Where the time goes (session 20, a cProfile of -n 15360 beside two trainings): 96% in
# RecurrentPPO.train, 3% collecting. The robots' episodes start inside every sequence, so
# sb3-contrib's _process_sequence steps the LSTM one time step at a time (its fast path needs
# no episode start in the minibatch): each of the 8 minibatches of an epoch loops 128 steps.
# One minibatch per epoch (-params batch_size:7680, -n 23040 beside two trainings): 270
# agent-steps/s, about 3 s a gradient step; fewer epochs are the next lever.
# SequenceLstmPolicy (experiments/policies/sequence_lstm.py, session 21) runs each minibatch's
# sequences in one LSTM call, the same numbers as the loop (tests/test_sequence_lstm.py):
# -n 23040 beside one other training took 90.6 s against MlpLstmPolicy's 154.7 s; what is left
# is the LSTM's own forward and backward over sequences padded to the minibatch's longest.

nav_circle3_fig6_1_tuned_near: &nav_lstm   # Table 6.2 with the Optuna weights, l_neg 0.2
  env: multi_robot_navigation_v0
  env_kwargs: &circle3_rewards
    map_name: fig6_1
    distance_reward: progress
    r_goal: 2.064647181332226        # zoo_configs/ppo.yml's nav_circle3_fig6_1_tuned_near
    c_world: 0.22766130660474146
    c_agent: 0.1049321626862791
    r_dir_max: 0.23578241082845536
    r_dist_max: 0.2773764343841548
    l_neg: 0.2
  n_timesteps: !!float 6e6
  policy: SequenceLstmPolicy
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
  policy_kwargs: "dict(features_extractor_class=LaserCNN, net_arch=[], lstm_hidden_size=128)"

# nav_circle3_fig6_1_tuned_near within a session's core (session 21): 4 epochs instead of 10
# (-n 23040 at batch 1920: 49 s beside one training, against 91 s at 10 epochs and batch 960)
# and half the budget, 3e6 agent-steps.
nav_circle3_fig6_1_tuned_near_short: &circle3_lstm_short
  <<: *nav_lstm
  n_timesteps: !!float 3e6
  n_epochs: 4

nav_car2_random:                  # Table 6.4: two car-like robots, random maps of Fig. 6.9
  <<: *nav_lstm
  env_kwargs: {map_name: car2_random, distance_reward: progress}
  batch_size: 640

# nav_car2_random within what was left of a session's core (session 21): 4 epochs, as the
# circles' short row, and a third of the budget, 2e6 agent-steps.
nav_car2_random_short: &car2_lstm_short
  <<: *nav_lstm
  env_kwargs: {map_name: car2_random, distance_reward: progress}
  batch_size: 640
  n_timesteps: !!float 2e6
  n_epochs: 4

# The short rows continued by -i to a longer budget (session 22): the same settings, so a
# config that says the total; trained as
#   python -m experiments.train --algo ppo_lstm --env <exp> -f logs --seed 0 -n <more> \
#     -i results/trained_agents/ppo_lstm/<short exp>_1/<short exp>.zip
# (the learning rate is constant, so continuing is the same as one longer run but for the
# rollout's env seeds). train_info.yml's resumed_from names the short run.
nav_circle3_fig6_1_tuned_near_6m:   # nav_circle3_fig6_1_tuned_near_short + 3e6
  <<: *circle3_lstm_short
  n_timesteps: !!float 6e6

nav_circle3_fig6_1_tuned_near_8m:   # nav_circle3_fig6_1_tuned_near_6m + 2e6
  <<: *circle3_lstm_short
  n_timesteps: !!float 8e6

nav_car2_random_5m:               # nav_car2_random_short + 3e6
  <<: *car2_lstm_short
  n_timesteps: !!float 5e6

# The recurrent cars' failures are collisions, 28.7% of them with each other at 2M (make
# time-loss): the robot-robot penalty of the best feed-forward car rows (nav_car2_random_penalty
# of zoo_configs/ppo.yml, c_agent 10), resumed from nav_car2_random_5m for 2e6 more:
#   python -m experiments.train --algo ppo_lstm --env nav_car2_random_5m_penalty -f logs --seed 0 \
#     -n 2000000 -i results/trained_agents/ppo_lstm/nav_car2_random_5m_1/nav_car2_random_5m.zip
nav_car2_random_5m_penalty:       # 7e6 agent-steps in all
  <<: *car2_lstm_short
  env_kwargs: {map_name: car2_random, distance_reward: progress, c_agent: 10.0}
  n_timesteps: !!float 7e6

# The 3 circles' failures at 6M are timeouts of the farthest robots, driving at v_max for all
# 126 steps (results/tables/time_loss_nav_circle3_fig6_1_tuned_near_6m.md: their path 1.22
# times the straight line, which is the whole budget of 12.6 m for their 10.36 m), while a
# timeout is a truncation that learners bootstrap from: the step limit is not in the return.
# One change from nav_circle3_fig6_1_tuned_near_8m: the timeout a termination (the env's
# timeout='terminate'), which the LSTM, reset at each robot's episode start, can count to.
#   python -m experiments.train --algo ppo_lstm --env nav_circle3_fig6_1_tuned_near_8m_timeout \
#     -f logs --seed 0 -n 2000000 \
#     -i results/trained_agents/ppo_lstm/nav_circle3_fig6_1_tuned_near_6m_1/nav_circle3_fig6_1_tuned_near_6m.zip
nav_circle3_fig6_1_tuned_near_8m_timeout: &circle3_lstm_timeout   # 8e6 agent-steps in all
  <<: *circle3_lstm_short
  env_kwargs:
    <<: *circle3_rewards
    timeout: terminate
  n_timesteps: !!float 8e6

# Results (seed 0, 1000 test episodes; results/tables/seed001_memory.md): 8M 85.6%, 8M with the
# timeout a termination 88.4%, that run continued to 10M 86.2%: the 8M rows differ by as much as
# one run's checkpoints do.
nav_circle3_fig6_1_tuned_near_10m_timeout:   # nav_circle3_fig6_1_tuned_near_8m_timeout + 2e6
  <<: *circle3_lstm_timeout
  n_timesteps: !!float 1e7

# Session 24 (issue 18): the two tries below resume a shipped row for 2e6 more, one change each;
# a continuing config's hyperparameters apply on resume (experiments/train.py, as the RL Zoo's
# _load_pretrained_agent), its policy_kwargs do not.
# The 3 circles: 88.4% at 8M and 86.2% at 10M with a constant rate of 3e-4, a spread as wide as
# the rows' differences; a third of the rate for the last 2M, so that each update moves the
# policy less:
#   python -m experiments.train --algo ppo_lstm --env nav_circle3_fig6_1_tuned_near_10m_timeout_lr1e4 \
#     -f logs --seed 0 -n 2000000 \
#     -i results/trained_agents/ppo_lstm/nav_circle3_fig6_1_tuned_near_8m_timeout_1/nav_circle3_fig6_1_tuned_near_8m_timeout.zip
nav_circle3_fig6_1_tuned_near_10m_timeout_lr1e4:   # nav_circle3_fig6_1_tuned_near_8m_timeout + 2e6
  <<: *circle3_lstm_timeout
  n_timesteps: !!float 1e7
  learning_rate: !!float 1e-4

# The 2 cars: at 7M with the robot-robot penalty of 10 (nav_car2_random_5m_penalty), 43.9% of the
# robots hit a wall, after 0.76 of their straight line at full speed, and mostly the robots whose
# straight path crosses the other's (make time-loss: 0.83 crossings against 0.16 for those that
# arrive). The wall penalty of 10 froze the feed-forward cars (nav_car2_random_penalties of
# zoo_configs/ppo.yml: 70% timeouts); here 3, between that and Table 6.1's 1.2:
#   python -m experiments.train --algo ppo_lstm --env nav_car2_random_9m_penalty_wall3 -f logs \
#     --seed 0 -n 2000000 \
#     -i results/trained_agents/ppo_lstm/nav_car2_random_5m_penalty_1/nav_car2_random_5m_penalty.zip
nav_car2_random_9m_penalty_wall3:   # nav_car2_random_5m_penalty + 2e6
  <<: *car2_lstm_short
  env_kwargs: {map_name: car2_random, distance_reward: progress, c_agent: 10.0, c_world: 3.0}
  n_timesteps: !!float 9e6
