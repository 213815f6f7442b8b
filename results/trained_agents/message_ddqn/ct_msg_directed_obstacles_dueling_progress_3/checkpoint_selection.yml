best: &id001
  checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4467.183774012178
command: python -m experiments.select_checkpoint --algo message_ddqn --env ct_msg_directed_obstacles_dueling_progress
  --run logs/message_ddqn/ct_msg_directed_obstacles_dueling_progress_1 --last 20 --metric
  team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -5995.450643128783
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -5155.510503025134
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -5281.331082637231
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -5554.138074021274
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5359.630955637271
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -6102.481768337615
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -5169.731492317848
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -5373.48626150452
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -5661.7933247138435
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -5327.100383411483
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -5037.969249344123
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -4965.109465542107
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -5525.571290534007
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5252.705855440687
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -5214.241014509202
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -4963.3724288561125
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4913.137294600547
- *id001
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4523.790403906652
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4735.093906966643
seeds: training seed + 10000, 10 episodes
