best: &id001
  checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -4939.357783360913
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_nonconvex_dueling_progress
  --run logs/ddqn/ct_ddqn_nonconvex_dueling_progress_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -6262.113845724434
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -5875.53717678317
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -5979.3830265353145
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -5090.206018923348
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5150.338699751397
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -4980.26204541085
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -5047.214119857322
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -5032.158250900101
- *id001
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -5297.755370409217
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -5199.020483245479
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5430.137436034469
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -6107.302270378197
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5816.021459577726
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -5192.368924533812
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5583.317828529553
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -6529.764959645809
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -6261.803947096482
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -6085.684196886034
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5836.568571596957
seeds: training seed + 10000, 10 episodes
