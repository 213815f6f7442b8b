best: &id001
  checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2340.7499379890337
command: python -m experiments.select_checkpoint --algo dqn --env ct_dqn_baseline_dueling_progress
  --run logs/dqn/ct_dqn_baseline_dueling_progress_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -3974.317848054188
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -3738.6653352147478
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -3483.8336776598235
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -3601.4790256868864
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -3305.36916201219
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -2913.589070044772
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -3187.1899154657804
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -3009.305683831342
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -2982.555931659685
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -2963.338897300547
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -2997.4082744275247
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -3141.3659570695545
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -3594.630622654638
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -3598.5308095210116
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -2578.3189589021995
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -2645.534984194874
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -2450.303954294909
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -3172.3800924242155
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -3520.1928711483138
- *id001
seeds: training seed + 10000, 10 episodes
