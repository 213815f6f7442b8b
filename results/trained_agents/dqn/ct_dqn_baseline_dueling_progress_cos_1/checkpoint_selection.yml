best: &id001
  checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -1094.1000375902163
command: python -m experiments.select_checkpoint --algo dqn --env ct_dqn_baseline_dueling_progress_cos
  --run logs/dqn/ct_dqn_baseline_dueling_progress_cos_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -1274.3897803537607
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -1277.6972904752529
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -1229.2343384009614
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -1693.0492518632236
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -1320.536741679931
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -1282.5455230549537
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -1275.6499374468253
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -1273.0075259775226
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -1129.9810137174122
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -1125.019271388323
- *id001
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -1301.752682332748
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -1185.8287490523496
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -1626.0681406171577
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -1169.5095662264796
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -1369.2620629110127
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -1464.6140286627103
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -1489.1196735350688
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -1366.057218188902
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -1347.4368063939905
seeds: training seed + 10000, 10 episodes
