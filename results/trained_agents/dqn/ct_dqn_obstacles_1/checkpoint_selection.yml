best: &id001
  checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4302.222145964457
command: python -m experiments.select_checkpoint --algo dqn --env ct_dqn_obstacles
  --run logs/dqn/ct_dqn_obstacles_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -6650.808508478256
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -7820.537846319383
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -7336.804077781616
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -5543.3028624334775
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -6417.039523415597
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -8075.80274597955
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -7732.10723494897
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -7355.977422841315
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -8117.149315577279
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -7479.0896672051285
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -7639.461281063557
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5651.7649652067
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -6938.046940144482
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4607.43641786084
- *id001
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -4866.194663944243
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5465.868811662347
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -7176.351625811172
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -5042.87004504289
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4828.524238069065
seeds: training seed + 10000, 10 episodes
