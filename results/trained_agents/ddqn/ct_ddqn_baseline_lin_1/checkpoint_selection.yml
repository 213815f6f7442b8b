best: &id001
  checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -2265.6058113012577
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline_lin
  --run logs/ddqn/ct_ddqn_baseline_lin_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -4341.697389463967
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -6703.875766403044
- *id001
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -7756.781706695346
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5454.0824930252
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -7128.762239111324
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -6503.447019334291
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -9000.0
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -7337.360634932416
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -7546.3548370069475
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -6189.233948503845
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -4832.692957547891
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -6017.877127010428
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -6603.072328869757
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -6221.333647249253
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5984.527436133505
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5948.573665464288
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -5840.223119823471
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -5187.597793475969
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5325.694739073055
seeds: training seed + 10000, 10 episodes
