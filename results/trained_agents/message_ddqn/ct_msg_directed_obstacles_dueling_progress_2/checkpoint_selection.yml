best: &id001
  checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5403.4564451688
command: python -m experiments.select_checkpoint --algo message_ddqn --env ct_msg_directed_obstacles_dueling_progress
  --run logs/message_ddqn/ct_msg_directed_obstacles_dueling_progress_2 --last 20 --metric
  team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -6068.417620514546
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -6922.253679521533
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -9000.0
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -8560.182662849376
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -7360.984771179904
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -8193.97606104285
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -6432.918136721177
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -7589.69106163939
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -8698.9530099252
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -6426.49439284661
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -8884.053582666314
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -7424.0675080533665
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -6054.161073873137
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -6203.686392421721
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -7607.3263862613585
- *id001
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5564.9917025246605
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -7970.988865933026
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -6385.379009712395
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -6324.687695160222
seeds: training seed + 10000, 10 episodes
