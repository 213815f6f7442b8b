best: &id001
  checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -6303.54837728655
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_nonconvex
  --run logs/ddqn/ct_ddqn_nonconvex_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -7752.326847972416
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -8703.545405961893
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -8608.797331592341
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6811.176087949041
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -8584.297985468093
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -8946.534562874656
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -7827.814999362134
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -8603.759301254708
- *id001
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -8783.649155745534
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -7864.907960483452
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -8687.997874978702
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -8714.877712125059
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -8424.302417604213
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -9257.202846187112
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -8958.570780454378
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -8978.210656589617
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -8300.585157584024
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -8940.515050541024
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -8970.093499625942
seeds: training seed + 10000, 10 episodes
