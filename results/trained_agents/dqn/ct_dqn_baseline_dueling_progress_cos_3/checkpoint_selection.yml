best: &id001
  checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -1183.9563140915889
command: python -m experiments.select_checkpoint --algo dqn --env ct_dqn_baseline_dueling_progress_cos
  --run logs/dqn/ct_dqn_baseline_dueling_progress_cos_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -1535.3377222457984
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -1188.723440016686
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -1311.8157539417584
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -1221.862157827915
- *id001
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -1243.757312540181
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -1220.4155675671877
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -1229.9331392881563
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -1214.8238857174797
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -1304.1266358194673
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -1306.6974975244461
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -1266.9634355174078
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -1311.1638269534546
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -1305.6954871492146
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -1263.3948016754161
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -1263.5455053584483
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -1262.4752123138837
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -1242.419377880646
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -1233.361497798925
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -1249.526250967278
seeds: training seed + 10000, 10 episodes
