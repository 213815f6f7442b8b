best: &id001
  checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4520.282353063422
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_horizon_obstacles_dueling_progress
  --run logs/ddqn/ct_ddqn_horizon_obstacles_dueling_progress_1 --last 20 --metric
  team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -8999.746462463441
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -8999.633970071623
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -6610.377992698115
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6555.057125122235
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5775.676809126836
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -6435.363703255156
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -7279.370556994478
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -8999.429377756363
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -5156.184009715395
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -5097.493653091644
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -5011.30421656231
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5088.9310445106
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -5766.484444515375
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -7393.431089273232
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -6232.238261169253
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5249.849130691498
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5127.990651496131
- *id001
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -5186.86463623159
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5188.053884038776
seeds: training seed + 10000, 10 episodes
