best: &id001
  checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -2663.454007853773
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline
  --run logs/ddqn/ct_ddqn_baseline_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -6478.054386943136
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -3109.416012856861
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -4694.4444285057025
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -5539.157935565102
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -4694.498350949075
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -3803.5972537813514
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -2739.9420352892125
- *id001
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -3042.7380413083
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -4117.643225945085
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -3630.2717776577774
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -3935.9616837718872
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -4767.564866561193
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4598.958804158132
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4547.2182639754665
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -4395.899598618463
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4567.699771982147
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4546.872304131959
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4316.879186076365
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -3925.2294418102147
seeds: training seed + 10000, 10 episodes
