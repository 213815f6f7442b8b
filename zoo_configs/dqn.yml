# DQN for seed 002 (collective transport), off the shelf from SB3, in the RL Zoo format.
# REFERENCE.md (the authors' code): MLP 64-128, ReLU, RMSprop, lr 1e-4, epsilon 1 -> 0.01,
# batch 100, buffer 1e5, the target copied every 1000 steps. Ours where it differs:
# gamma 0.995, not 0.99997 (values of -2 a tick over a 33,000-tick horizon, -66,000,
# swamp the differences the team must learn; 0.995 looks 200 ticks = 20 s ahead);
# SB3's Huber loss, not MSE; one gradient step per two ticks (8 transitions of the 4
# robots). 0.5M agent-steps (125k ticks, about 28 episodes at the 4500-tick limit, of the
# paper's 1000): at 1.5M (ct_dqn_baseline_long) the greedy team still never moved the
# object, so the session's hours went to other rows. One env copy, the 4 robots sharing
# the network. SB3's epsilon-greedy; held random actions (DoubleDQN's exploration_hold=100)
# were tried on ct_ddqn_baseline for 300k agent-steps: still no motion.

ct_dqn_baseline: &ct_dqn
  env: collective_transport_v0
  env_kwargs: {layout: baseline}
  n_timesteps: !!float 5e5
  policy: MlpPolicy
  n_envs: 1
  learning_rate: !!float 1e-4
  buffer_size: 100000
  learning_starts: 10000
  batch_size: 100
  gamma: 0.995
  train_freq: 2
  gradient_steps: 1
  target_update_interval: 1000
  exploration_fraction: 0.3
  exploration_initial_eps: 1.0
  exploration_final_eps: 0.01
  policy_kwargs: "dict(net_arch=[64, 128], optimizer_class=th.optim.RMSprop)"

ct_dqn_obstacles:                 # the paper's claim that DQN fails to learn here (its rows
  <<: *ct_dqn                     # drop DQN from then on): checked with the same settings
  env_kwargs: {layout: obstacles}

ct_dqn_baseline_long:             # the first budget, 1.5M agent-steps: a check that more
  <<: *ct_dqn                     # training alone does not start the object moving
  n_timesteps: !!float 1.5e6
