best: &id001
  checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4563.614114668869
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_obstacles
  --run logs/ddqn/ct_ddqn_obstacles_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -4567.656356386219
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -5426.429085888164
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -7198.065643068716
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6979.591982104466
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -6815.439653227174
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -7346.445884295086
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -6000.341020046189
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -7096.176516864852
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -6945.696143019319
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -6326.876276649227
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -6689.985335296837
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5601.742036460944
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -5341.781858928806
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4893.95547741037
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4566.4018379823365
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5274.92276851384
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5267.786783341447
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -5960.892592544396
- *id001
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4798.418889150254
seeds: training seed + 10000, 10 episodes
