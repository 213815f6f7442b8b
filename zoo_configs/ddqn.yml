# Double DQN for seed 002 (experiments/algos/dqn_family.py), the DQN settings of
# zoo_configs/dqn.yml (8 env copies, batch 256, the target copied every 1000 gradient steps:
# see there why); horizon learning is HorizonReplayBuffer (runs of 10 consecutive
# transitions, our choice: the seed does not give the length).

ct_ddqn_baseline: &ct_ddqn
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

ct_ddqn_horizon_baseline: &ct_horizon
  <<: *ct_ddqn
  replay_buffer_class: HorizonReplayBuffer
  replay_buffer_kwargs: "dict(horizon=10)"

ct_ddqn_obstacles:
  <<: *ct_ddqn
  env_kwargs: {layout: obstacles}

ct_ddqn_horizon_obstacles:
  <<: *ct_horizon
  env_kwargs: {layout: obstacles}

ct_ddqn_nstep_obstacles:          # beyond the paper: SB3's n-step returns (5 ticks)
  <<: *ct_ddqn
  env_kwargs: {layout: obstacles}
  n_steps: 5

ct_ddqn_nonconvex:
  <<: *ct_ddqn
  env_kwargs: {layout: nonconvex}

ct_ddqn_horizon_nonconvex:
  <<: *ct_horizon
  env_kwargs: {layout: nonconvex}

ct_ddqn_nonconvex_random:         # the seed's proposal: the V on the start-goal line
  <<: *ct_ddqn
  env_kwargs: {layout: nonconvex_random}

ct_ddqn_nonconvex_narrow:         # the seed's other proposal: an arena 5 m wide
  <<: *ct_ddqn
  env_kwargs: {layout: nonconvex_narrow}
