# Double DQN with a message head (experiments/algos/dqn_family.py: MessageDDQN) for seed
# 002's communication rows: the motion and message heads share the DQN settings of
# zoo_configs/ddqn.yml and its horizon buffer. `message_bonus` > 0 (the last entry) is the
# seed's future work, a reward tied to what the receiver does next (see the env).

ct_msg_directed_obstacles: &ct_msg
  env: collective_transport_v0
  env_kwargs: {layout: obstacles, comm: directed}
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
  replay_buffer_class: HorizonReplayBuffer
  replay_buffer_kwargs: "dict(horizon=10)"
  policy_kwargs: "dict(net_arch=[64, 128], optimizer_class=th.optim.RMSprop)"

ct_msg_undirected_obstacles:
  <<: *ct_msg
  env_kwargs: {layout: obstacles, comm: undirected}

ct_msg_directed_nonconvex:
  <<: *ct_msg
  env_kwargs: {layout: nonconvex, comm: directed}

ct_msg_undirected_nonconvex:
  <<: *ct_msg
  env_kwargs: {layout: nonconvex, comm: undirected}

ct_msg_bonus_nonconvex:           # beyond the paper: the mutual-information message reward
  <<: *ct_msg
  env_kwargs: {layout: nonconvex, comm: undirected, message_bonus: 0.1}

# Issue 15: the message rows with the recipe of zoo_configs/ddqn.yml's
# ct_ddqn_baseline_dueling_progress (one V, each head its own advantages; the env's potential
# shaping of the paper's gamma, learned at 0.995), against ct_ddqn_horizon_obstacles_dueling_progress
ct_msg_directed_obstacles_dueling_progress: &ct_msg_dueling_progress
  <<: *ct_msg
  policy: DuelingMlpPolicy
  env_kwargs: {layout: obstacles, comm: directed, shaping: 1.0, shaping_gamma: 0.99997}

ct_msg_undirected_obstacles_dueling_progress:
  <<: *ct_msg_dueling_progress
  env_kwargs: {layout: obstacles, comm: undirected, shaping: 1.0, shaping_gamma: 0.99997}
