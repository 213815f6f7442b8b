best: &id001
  checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -1336.3032760901772
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_horizon_baseline_dueling_progress
  --run logs/ddqn/ct_ddqn_horizon_baseline_dueling_progress_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -5274.795437760325
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -4209.092909597937
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -5261.022144993438
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6427.368017904237
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -2821.3247657254497
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -5417.3827613823105
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -5652.289161913488
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -3273.7730641529706
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -2357.1025702835004
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -4994.268119693562
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -2281.928205625845
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -2382.253584066487
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -2067.277303242833
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -2377.678608982546
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -2096.256928735992
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -2445.131628662408
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -1729.4369849788818
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -2400.2932974081477
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -2562.20682944581
- *id001
seeds: training seed + 10000, 10 episodes
