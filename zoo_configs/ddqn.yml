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

# Beyond the paper (issue 15's diagnosis): each action held for 5 ticks (a decision every
# 0.5 s, the env's `hold`). The paper's action and reward per tick are kept; a decision's
# reward is its 5 ticks' sum. Two things change for the learner: an action's effect on the
# return is 5x larger against the same noise (the gap between the 9 actions' Q-values was
# 0.0008 of |Q| ~ 200 per tick), and gamma 0.995 a decision looks 1000 ticks ahead, not 200,
# far enough to see that speed brings the episode's end nearer (the failing seeds drive
# the object towards the goal at about -1 a tick, too slowly to arrive). 2.4M decisions =
# 12M ticks per robot, 1.5x the paper rows' 8M, for a third of their gradient steps.
ct_ddqn_baseline_hold5: &ct_ddqn_hold5
  <<: *ct_ddqn
  env_kwargs: {layout: baseline, hold: 5}
  n_timesteps: !!float 2.4e6
  exploration_fraction: 0.15

ct_ddqn_obstacles_hold5:
  <<: *ct_ddqn_hold5
  env_kwargs: {layout: obstacles, hold: 5}

ct_ddqn_nonconvex_hold5:
  <<: *ct_ddqn_hold5
  env_kwargs: {layout: nonconvex, hold: 5}
