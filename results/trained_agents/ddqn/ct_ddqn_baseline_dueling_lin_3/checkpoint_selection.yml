best: &id001
  checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -2494.4771981839754
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline_dueling_lin
  --run logs/ddqn/ct_ddqn_baseline_dueling_lin_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- *id001
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -3426.940399043371
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -3364.2042565052934
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -3683.921303593162
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -2924.622585664683
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -2958.2627031490965
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -3796.1076254328373
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -3725.0420690778105
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -2788.3198014444415
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -3786.886975895369
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -3533.118480405522
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -3939.8140724870004
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -4590.163011943026
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4532.989842541162
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4380.68810529132
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -4333.659285204495
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4336.917236311773
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4411.762104868369
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4286.638740395902
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4180.010472322401
seeds: training seed + 10000, 10 episodes
