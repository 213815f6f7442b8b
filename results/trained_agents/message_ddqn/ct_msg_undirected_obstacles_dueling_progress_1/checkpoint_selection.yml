best: &id001
  checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -3994.31003310058
command: python -m experiments.select_checkpoint --algo message_ddqn --env ct_msg_undirected_obstacles_dueling_progress
  --run logs/message_ddqn/ct_msg_undirected_obstacles_dueling_progress_1 --last 20
  --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -6096.988292388201
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -7052.139274947718
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -6494.210124233242
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -7543.288964101806
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5297.702901687549
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -5875.496230072915
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -6670.207780407765
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -4607.331034896778
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -4505.23913979281
- *id001
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -4574.831642876388
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -4829.59694372223
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -5375.0849315128635
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5220.908865688048
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4932.4555811249975
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5878.412379254063
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5346.2539467832385
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -5068.273244494051
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -5135.637588221925
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5706.990674199808
seeds: training seed + 10000, 10 episodes
