# sb3-contrib's QR-DQN (Dabney et al. 2018: the return of each action as quantiles; 200 on Atari) on seed
# 002, beyond the paper (issue 18 welcomes a distributional DQN as a beyond row), here with 25
# quantiles (the loss compares every pair, so its cost grows with their square: at 50 one
# gradient step took 3x as long as at 25; experiments/algos/qrdqn.py), and the DQN
# recipe of zoo_configs/dqn.yml (8 env copies, batch 256, lr 1e-4 RMSprop, the target copied
# every 1000 gradient steps, epsilon 1 -> 0.01 over 1.2M agent-steps, gamma 0.995) with the
# env of ct_dqn_baseline_dueling_progress_cos (potential shaping of the paper's gamma, cos of
# the goal angle observed); QR-DQN has no dueling head, so its network is the plain 64-128.

ct_qrdqn_baseline_progress_cos:
  env: collective_transport_v0
  env_kwargs: {layout: baseline, shaping: 1.0, shaping_gamma: 0.99997, goal_cos: true}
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
  policy_kwargs: "dict(net_arch=[64, 128], n_quantiles=25, optimizer_class=th.optim.RMSprop)"
