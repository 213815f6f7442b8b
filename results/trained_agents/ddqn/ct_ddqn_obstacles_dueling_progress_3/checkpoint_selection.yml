best: &id001
  checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -2349.860226998567
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_obstacles_dueling_progress
  --run logs/ddqn/ct_ddqn_obstacles_dueling_progress_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -8036.82148050644
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -7317.209479369936
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -5291.302436620446
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -3744.507135967203
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5569.343726202372
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -6533.289715456189
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -5710.618777826351
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -2645.4222684251017
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -3082.6853964743045
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -2763.005828536066
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -3476.212906817459
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -2894.9497012781294
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -3329.6673313944666
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -3251.045684168329
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -3142.0290307384844
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -2936.375894697919
- *id001
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4000.6661172260815
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -3730.5945823764923
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4086.8403273213453
seeds: training seed + 10000, 10 episodes
