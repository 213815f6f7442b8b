best: &id001
  checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -3314.3997164757734
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_horizon_obstacles
  --run logs/ddqn/ct_ddqn_horizon_obstacles_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -9000.0
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -5276.3479214955905
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -9000.0
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -5158.492247342676
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -6978.983063943
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -6924.381437673272
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -5210.174216500146
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -4641.264772114742
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -5396.727276753303
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -9000.0
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -4363.072354151857
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5910.892442042141
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -4951.929822245968
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -7582.218321343373
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4664.05980159274
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5605.995197345566
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4973.774543388007
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -6645.989479631248
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4653.610735218868
- *id001
seeds: training seed + 10000, 10 episodes
