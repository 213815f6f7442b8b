best: &id001
  checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2533.0587390520727
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline_dueling_progress
  --run logs/ddqn/ct_ddqn_baseline_dueling_progress_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -7046.918166422937
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -3749.020457610989
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -3419.44472846329
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -3409.000939428908
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -6404.559924564688
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -4974.032665229221
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -5838.653096598678
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -4649.161620889778
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -2915.0352800131673
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -4769.928619975578
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -5900.7404949413
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5944.914211893366
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -4755.419765880977
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4139.884875563892
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4234.976474467425
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -3413.2938739176525
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -3890.6461890146347
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4704.68970709263
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4525.5091355926825
- *id001
seeds: training seed + 10000, 10 episodes
