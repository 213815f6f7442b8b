best: &id001
  checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -1107.5015279419742
command: python -m experiments.select_checkpoint --algo qrdqn --env ct_qrdqn_baseline_progress_cos
  --run logs/qrdqn/ct_qrdqn_baseline_progress_cos_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -3220.7998031926045
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -3202.1760347254412
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -3210.9731586729185
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -1358.2367898815796
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -1283.6022809966678
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -1214.6962720397119
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -1204.40559948699
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -1186.5969557935236
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -1175.685410947389
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -1161.4130803149144
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -1137.989239785256
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -1189.7547234715814
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -1162.8078831801283
- *id001
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -1135.2354834998164
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -1127.361515245412
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -1129.306729386944
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -1170.4108412404896
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -1152.1430695904678
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -1127.683214737859
seeds: training seed + 10000, 10 episodes
