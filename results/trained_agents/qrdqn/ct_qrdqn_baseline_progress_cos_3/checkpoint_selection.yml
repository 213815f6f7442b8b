best: &id001
  checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -1044.007696821955
command: python -m experiments.select_checkpoint --algo qrdqn --env ct_qrdqn_baseline_progress_cos
  --run logs/qrdqn/ct_qrdqn_baseline_progress_cos_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -1055.1494950811666
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -1054.4090388941654
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -1050.1576318623074
- *id001
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -1058.282159358721
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -1064.818495399523
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -1082.7007492520975
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -1089.6358474681067
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -1090.5783844210127
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -1104.9630897894672
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -1117.4569961856887
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -1122.2838377768674
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -1132.4850097261897
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -1131.8327067588712
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -1159.1837171837935
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -1154.3497525609478
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -1156.7536735270992
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -1160.2228506034314
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -1165.8560404209602
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -1174.9625396753686
seeds: training seed + 10000, 10 episodes
