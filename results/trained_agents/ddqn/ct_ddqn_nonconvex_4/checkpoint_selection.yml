best: &id001
  checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4871.267621119017
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_nonconvex
  --run logs/ddqn/ct_ddqn_nonconvex_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -5247.6005087457825
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -5779.96163251381
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -6433.883624224067
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6861.055671653025
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -6416.751657090623
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -7495.217582783754
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -7730.4279465674
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -8679.524836718701
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -8999.54677595008
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -6054.623550789817
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -5946.080748758635
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5467.758455103254
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -5525.386948989236
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5599.012650734401
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -5447.31606344209
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5239.489974988316
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4933.312597586816
- *id001
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4891.9221891890875
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5205.08347928921
seeds: training seed + 10000, 10 episodes
