batch_size: 256
buffer_size: 300000
env: swarmzoo/ObstacleAvoidanceGoal-v0
env_kwargs:
  c_collision: 150.0
  pairs: random
gamma: 0.99
gradient_steps: 1
learning_rate: 0.001
learning_starts: 5000
n_envs: 4
n_timesteps: 42212
policy: MultiInputPolicy
policy_kwargs: dict(net_arch=[256, 256], n_critics=2, features_extractor_class=GoalFrameExtractor)
replay_buffer_class: TerminalHerReplayBuffer
replay_buffer_kwargs: dict(n_sampled_goal=4, goal_selection_strategy='future', copy_info_dict=True)
tau: 0.05
train_freq: 1
