best: &id001
  checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -4977.708316192241
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_nonconvex
  --run logs/ddqn/ct_ddqn_nonconvex_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -5957.446164891469
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -5653.901174156873
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -6002.8257212543895
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6036.151704283899
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5795.035237861609
- *id001
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -5105.5194240846295
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -6626.2808176212275
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -6316.619832087517
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -5291.9399278364945
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -6062.82844652399
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5218.660530539442
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -6203.945012725986
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5671.691815567675
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -6011.286713352616
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -7430.335829312779
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5465.167002156
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -6225.751194415088
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -5703.691854336546
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -6594.141281127808
seeds: training seed + 10000, 10 episodes
