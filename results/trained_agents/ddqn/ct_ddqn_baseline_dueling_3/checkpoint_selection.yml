best: &id001
  checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -2422.0618466239475
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline_dueling
  --run logs/ddqn/ct_ddqn_baseline_dueling_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -3516.830415021223
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -2879.2617021851465
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -5036.493377633064
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -4307.653735922866
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -4878.456805086162
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -4321.000249037761
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -4568.148666921765
- *id001
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -4573.923843275584
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -3304.460558466514
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -5071.699114257872
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -4403.915100284119
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -8740.251024465137
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -3543.7646489958925
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -5377.089993742208
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -4699.219995974415
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -7871.05323799927
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4744.493864951256
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -5678.436707075957
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -3359.5446346243953
seeds: training seed + 10000, 10 episodes
