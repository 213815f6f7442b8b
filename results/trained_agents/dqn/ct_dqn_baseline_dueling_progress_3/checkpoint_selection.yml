best: &id001
  checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -3736.285066283458
command: python -m experiments.select_checkpoint --algo dqn --env ct_dqn_baseline_dueling_progress
  --run logs/dqn/ct_dqn_baseline_dueling_progress_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -6730.284950456364
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -5479.210004826053
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -4675.722791075652
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -4722.234700084725
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5200.955311791882
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -5900.961330241956
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -5290.547853739683
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -5380.339738212734
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -4781.4298190138115
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -4213.360676702154
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -4422.853953891163
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -4083.541420250177
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -5685.393117877328
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5879.137039663385
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4737.100033614729
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -4084.251174048496
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4143.182015720218
- *id001
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4132.594316227127
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4089.5094325059463
seeds: training seed + 10000, 10 episodes
