best: &id001
  checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -5380.892782369689
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_horizon_baseline
  --run logs/ddqn/ct_ddqn_horizon_baseline_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -8920.125114841432
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -6545.322216915879
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -6381.016855057402
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -7651.389921948554
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -7033.070469878247
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -7021.065080621114
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -6605.5046332577185
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -6798.135565558278
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -6022.164317383455
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -7299.647227262483
- *id001
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -8872.308980929909
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -8845.458195987876
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5946.412220092005
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -8185.877062373118
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -6173.5146653049915
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -7236.051609749489
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -6150.190647053341
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -8377.401813958415
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -6475.3767854200805
seeds: training seed + 10000, 10 episodes
