best: &id001
  checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -7459.469750130209
command: python -m experiments.select_checkpoint --algo message_ddqn --env ct_msg_undirected_nonconvex
  --run logs/message_ddqn/ct_msg_undirected_nonconvex_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- *id001
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -9000.0
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -8673.384158483073
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -7999.000410133874
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -8862.000816405378
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -9000.0
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -8808.492205500761
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -8692.898689539801
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -8995.494812000079
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -8501.455652094975
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -9000.0
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -9000.0
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -8730.558552125189
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -7926.398162084185
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -8728.04273564645
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -8671.488630787308
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -8636.396902183857
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -8667.038751670294
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -8961.005928204962
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -8529.015123998193
seeds: training seed + 10000, 10 episodes
