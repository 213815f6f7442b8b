best: &id001
  checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5168.267725839955
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_obstacles_dueling_progress
  --run logs/ddqn/ct_ddqn_obstacles_dueling_progress_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -6179.168868943556
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -8689.99203030334
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -8679.692653342538
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -5481.504277752414
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5452.84093131057
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -7957.413395946972
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -6982.180082549156
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -7453.118917947829
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -8792.147516652938
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -5885.393476340681
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -6159.017437119139
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5730.068216524638
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -6705.336888517899
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -8165.112899248503
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -6856.5636419174625
- *id001
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -6303.024193879433
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -5707.0687958275
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -6168.734332330651
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5881.164134455294
seeds: training seed + 10000, 10 episodes
