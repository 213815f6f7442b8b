best: &id001
  checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4973.731369660013
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_horizon_nonconvex
  --run logs/ddqn/ct_ddqn_horizon_nonconvex_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -8990.100305427506
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -7319.359383726382
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -9000.0
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -8788.735093929776
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -9000.0
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -9000.0
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -6564.309211192919
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -9000.0
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -8288.843770117881
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -5436.037716208043
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -7305.740596452264
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5570.531626682842
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -6113.162296290139
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5856.102987360029
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -5547.960030443796
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5192.572700020288
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -6043.763331231835
- *id001
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -6787.013462925812
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5793.298709088118
seeds: training seed + 10000, 10 episodes
