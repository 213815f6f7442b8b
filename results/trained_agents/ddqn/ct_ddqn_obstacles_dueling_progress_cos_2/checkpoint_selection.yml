best: &id001
  checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -1595.3477854968469
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_obstacles_dueling_progress_cos
  --run logs/ddqn/ct_ddqn_obstacles_dueling_progress_cos_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -2366.9193070085075
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -2436.588665607507
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -2500.1307508647537
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -2456.223662329933
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -2533.6820520820056
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -2002.834587759317
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -1920.1472414215684
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -2273.6647038385977
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -2788.4700873827273
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -1796.6693915834937
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -1817.5004162815883
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -1937.9532442775185
- *id001
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -1748.6673409827447
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -1615.1186789062872
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -1673.1840171427496
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -1766.4901917496377
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -1873.6753603816237
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -2588.781864071473
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2603.295365673228
seeds: training seed + 10000, 10 episodes
