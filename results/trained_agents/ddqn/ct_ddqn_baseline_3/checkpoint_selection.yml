best: &id001
  checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -7156.5138095292
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline
  --run logs/ddqn/ct_ddqn_baseline_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -7752.326847972416
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -8707.574717936735
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -8015.2340237616645
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -8371.510408814307
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -9562.012646874122
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -7450.964410444465
- *id001
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -9933.260466465432
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -9000.0
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -9021.24883510464
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -8915.09995576939
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -7525.055199189657
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -8340.720249823036
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -7624.5530033436535
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -8930.366331191695
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -8733.031622139752
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -8947.171748137198
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -8735.701899258787
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -8995.433835835214
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -9071.582574910808
seeds: training seed + 10000, 10 episodes
