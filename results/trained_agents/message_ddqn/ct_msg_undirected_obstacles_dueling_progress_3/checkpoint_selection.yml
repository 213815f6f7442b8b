best: &id001
  checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6327.51812541311
command: python -m experiments.select_checkpoint --algo message_ddqn --env ct_msg_undirected_obstacles_dueling_progress
  --run logs/message_ddqn/ct_msg_undirected_obstacles_dueling_progress_1 --last 20
  --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -6884.167286115526
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -7155.465758325273
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -7780.898755898501
- *id001
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -8050.978494151321
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -7785.526781208195
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -7339.257487398038
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -7665.428948049681
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -7682.950309918965
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -6578.507556498398
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -6720.628148926374
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -7394.570531542134
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -8681.96181093615
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -9143.578985351838
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -8612.344519084774
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -7308.750045492238
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -8652.66708190183
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -6799.12357389476
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -9753.563448426954
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -6771.133577190014
seeds: training seed + 10000, 10 episodes
