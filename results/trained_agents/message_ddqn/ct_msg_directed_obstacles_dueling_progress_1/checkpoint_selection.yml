best: &id001
  checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -5237.631560831504
command: python -m experiments.select_checkpoint --algo message_ddqn --env ct_msg_directed_obstacles_dueling_progress
  --run logs/message_ddqn/ct_msg_directed_obstacles_dueling_progress_1 --last 20 --metric
  team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -9026.74416290127
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -8999.666134965053
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -7744.147294214652
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6229.482237930413
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5771.032976844681
- *id001
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -6432.835826696501
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -6934.592809110733
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -5915.233075522128
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -5293.832256086596
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -6203.594474317251
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -7034.381900486575
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -8616.170608411847
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5788.851201920168
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -6409.07175073212
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5505.223917996795
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5360.792617375168
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -5966.508280690172
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -6124.577707444181
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5778.429107053932
seeds: training seed + 10000, 10 episodes
