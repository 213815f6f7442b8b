best: &id001
  checkpoint: rl_model_3400000_steps.zip
  steps: 3400000
  team_reward: -5351.958113348142
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_nonconvex_shaped
  --run logs/ddqn/ct_ddqn_nonconvex_shaped_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_200000_steps.zip
  steps: 200000
  team_reward: -9002.523927886172
- checkpoint: rl_model_400000_steps.zip
  steps: 400000
  team_reward: -8869.122018683782
- checkpoint: rl_model_600000_steps.zip
  steps: 600000
  team_reward: -7454.69316991079
- checkpoint: rl_model_800000_steps.zip
  steps: 800000
  team_reward: -8571.586831541139
- checkpoint: rl_model_1000000_steps.zip
  steps: 1000000
  team_reward: -8777.551815243944
- checkpoint: rl_model_1200000_steps.zip
  steps: 1200000
  team_reward: -6370.45599382873
- checkpoint: rl_model_1400000_steps.zip
  steps: 1400000
  team_reward: -7965.333892917969
- checkpoint: rl_model_1600000_steps.zip
  steps: 1600000
  team_reward: -6994.999523441463
- checkpoint: rl_model_1800000_steps.zip
  steps: 1800000
  team_reward: -6447.385079792267
- checkpoint: rl_model_2000000_steps.zip
  steps: 2000000
  team_reward: -6227.322497702047
- checkpoint: rl_model_2200000_steps.zip
  steps: 2200000
  team_reward: -7675.572668406547
- checkpoint: rl_model_2400000_steps.zip
  steps: 2400000
  team_reward: -6929.773079030466
- checkpoint: rl_model_2600000_steps.zip
  steps: 2600000
  team_reward: -6799.529109041943
- checkpoint: rl_model_2800000_steps.zip
  steps: 2800000
  team_reward: -6888.395004123432
- checkpoint: rl_model_3000000_steps.zip
  steps: 3000000
  team_reward: -5387.121432048073
- checkpoint: rl_model_3200000_steps.zip
  steps: 3200000
  team_reward: -6725.754687273182
- *id001
- checkpoint: rl_model_3600000_steps.zip
  steps: 3600000
  team_reward: -5515.874130264813
- checkpoint: rl_model_3800000_steps.zip
  steps: 3800000
  team_reward: -5434.286022263074
- checkpoint: rl_model_4000000_steps.zip
  steps: 4000000
  team_reward: -8570.480259321204
seeds: training seed + 10000, 10 episodes
