best: &id001
  checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -2933.2738187939317
command: python -m experiments.select_checkpoint --algo dqn --env ct_dqn_baseline
  --run logs/dqn/ct_dqn_baseline_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -5461.248403670745
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -4195.920622847513
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -6552.319262260506
- *id001
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -3553.444386673235
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -5304.822362851707
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -3286.624648928605
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -4671.7658571309785
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -4823.870688899424
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -4892.515343890651
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -6014.092689648385
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5345.010358811605
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -4449.730169477063
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5160.96701789224
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -5218.780726172848
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -8651.645057079313
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5728.542349651523
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4788.866122644189
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -5508.897747109354
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5838.332538921796
seeds: training seed + 10000, 10 episodes
