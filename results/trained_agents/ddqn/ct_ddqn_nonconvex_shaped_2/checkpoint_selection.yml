best: &id001
  checkpoint: rl_model_1200000_steps.zip
  steps: 1200000
  team_reward: -4701.426059329042
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_nonconvex_shaped
  --run logs/ddqn/ct_ddqn_nonconvex_shaped_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_200000_steps.zip
  steps: 200000
  team_reward: -9000.0
- checkpoint: rl_model_400000_steps.zip
  steps: 400000
  team_reward: -9000.0
- checkpoint: rl_model_600000_steps.zip
  steps: 600000
  team_reward: -9000.0
- checkpoint: rl_model_800000_steps.zip
  steps: 800000
  team_reward: -9000.0
- checkpoint: rl_model_1000000_steps.zip
  steps: 1000000
  team_reward: -6294.762447742664
- *id001
- checkpoint: rl_model_1400000_steps.zip
  steps: 1400000
  team_reward: -6107.587758704548
- checkpoint: rl_model_1600000_steps.zip
  steps: 1600000
  team_reward: -8251.409150240714
- checkpoint: rl_model_1800000_steps.zip
  steps: 1800000
  team_reward: -6564.153524373047
- checkpoint: rl_model_2000000_steps.zip
  steps: 2000000
  team_reward: -7207.129730777216
- checkpoint: rl_model_2200000_steps.zip
  steps: 2200000
  team_reward: -8462.908353550858
- checkpoint: rl_model_2400000_steps.zip
  steps: 2400000
  team_reward: -8392.171042143631
- checkpoint: rl_model_2600000_steps.zip
  steps: 2600000
  team_reward: -6262.352495413242
- checkpoint: rl_model_2800000_steps.zip
  steps: 2800000
  team_reward: -6886.2129301169525
- checkpoint: rl_model_3000000_steps.zip
  steps: 3000000
  team_reward: -6486.350970028734
- checkpoint: rl_model_3200000_steps.zip
  steps: 3200000
  team_reward: -6746.95579049647
- checkpoint: rl_model_3400000_steps.zip
  steps: 3400000
  team_reward: -5715.284984476641
- checkpoint: rl_model_3600000_steps.zip
  steps: 3600000
  team_reward: -7516.9418344239575
- checkpoint: rl_model_3800000_steps.zip
  steps: 3800000
  team_reward: -6190.05434723935
- checkpoint: rl_model_4000000_steps.zip
  steps: 4000000
  team_reward: -5962.265300918269
seeds: training seed + 10000, 10 episodes
