best: &id001
  checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -2249.3553820278385
command: python -m experiments.select_checkpoint --algo dqn --env ct_dqn_obstacles_dueling_progress
  --run logs/dqn/ct_dqn_obstacles_dueling_progress_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -4666.694230921371
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -3458.7674818390974
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -3269.2011833280108
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -3832.073300451688
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -3269.4879906893875
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -2520.8192368076175
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -2630.925375694408
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -2859.036103828295
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -3456.618090695182
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -2276.319393027444
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -2429.9287311924477
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -3367.7518094421857
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -3924.346191831196
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -3971.4674317600975
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -2779.692929734075
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -2581.524484687793
- *id001
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -2330.1161993839974
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -2449.0761079040667
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4687.946640349506
seeds: training seed + 10000, 10 episodes
