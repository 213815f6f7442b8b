best: &id001
  checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -3688.2544254445447
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline
  --run logs/ddqn/ct_ddqn_baseline_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -5150.183470637283
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -4041.4153545750005
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -4039.0860331695685
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -4351.213493573149
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -3890.9067562976866
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -4513.182488042557
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -4393.31554639884
- *id001
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -4621.596846539511
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -3868.700588570162
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -4186.412244698122
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -4821.376682145595
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -4475.685094217576
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5072.548360346156
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4784.283597013826
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5425.578680626477
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5609.309128991105
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4738.37780023099
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4892.884036239031
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4523.182281761203
seeds: training seed + 10000, 10 episodes
