best: &id001
  checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2322.8183671845
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_obstacles_dueling_progress
  --run logs/ddqn/ct_ddqn_obstacles_dueling_progress_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -4249.840518816699
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -4895.157903809408
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -6238.234264184545
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -4696.118552047595
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -3512.7382737400394
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -3970.6587577616237
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -3247.6215450407626
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -2846.659211442195
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -3358.369086281119
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -3773.573498810563
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -2908.9241087794535
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -3711.1294602259004
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -2593.726404487216
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4031.8551566092347
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -3486.3620293067515
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -3551.1043655414433
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4140.721927711691
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -3849.7169704614544
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -3223.1606942657804
- *id001
seeds: training seed + 10000, 10 episodes
