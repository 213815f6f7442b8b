best: &id001
  checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -1970.6109806217926
command: python -m experiments.select_checkpoint --algo dqn --env ct_dqn_baseline
  --run logs/dqn/ct_dqn_baseline_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -2236.4629938626144
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -2826.0797727919607
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -3731.9986060987476
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -3801.404569122661
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -7394.174634820348
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -4207.184406740792
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -2739.451916628098
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -4831.6105216022725
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -2463.112388513173
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -2178.1794555169085
- *id001
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -2179.9065835609645
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -2465.121407104971
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -2279.371827886724
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -3828.4582860136966
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -3358.4405840225795
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5172.866348554632
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -2254.450632677579
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -2644.831930090543
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2400.948001816395
seeds: training seed + 10000, 10 episodes
