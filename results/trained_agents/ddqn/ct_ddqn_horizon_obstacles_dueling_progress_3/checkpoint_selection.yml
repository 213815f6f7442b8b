best: &id001
  checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -2560.9332348288885
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_horizon_obstacles_dueling_progress
  --run logs/ddqn/ct_ddqn_horizon_obstacles_dueling_progress_3 --last 20 --metric
  team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -5808.698681824297
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -6686.127084287664
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -5118.395850928933
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6295.151116830026
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5865.915387414058
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -3961.8091449815824
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -4401.659282243616
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -2801.8545997612628
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -5416.4769494160955
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -4508.895718882271
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -2734.602121256813
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5544.585268058851
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -5148.755445134104
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4229.297924448409
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -3433.944427909424
- *id001
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4382.76361046537
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4441.732646793631
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -3975.248833401113
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4315.929471646899
seeds: training seed + 10000, 10 episodes
