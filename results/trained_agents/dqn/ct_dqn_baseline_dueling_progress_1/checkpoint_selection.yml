best: &id001
  checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -1554.4325100851527
command: python -m experiments.select_checkpoint --algo dqn --env ct_dqn_baseline_dueling_progress
  --run logs/dqn/ct_dqn_baseline_dueling_progress_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -2341.8982760694917
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -3428.1136518961075
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -4593.685991310438
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -3160.9211082009524
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -2813.294741816916
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -2518.750873272527
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -2837.534747155697
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -2721.9407729698496
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -2088.331767300432
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -2230.3063537264707
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -2282.0790781770456
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -2301.3529001996226
- *id001
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -1617.9881680313058
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -1868.4045751165595
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -1801.9072339632578
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -1592.1088484535626
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -1817.5891741118387
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -1928.679158402499
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2308.3200175034185
seeds: training seed + 10000, 10 episodes
