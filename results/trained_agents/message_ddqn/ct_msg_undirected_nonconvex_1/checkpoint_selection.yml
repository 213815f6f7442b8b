best: &id001
  checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4152.4622841061155
command: python -m experiments.select_checkpoint --algo message_ddqn --env ct_msg_undirected_nonconvex
  --run logs/message_ddqn/ct_msg_undirected_nonconvex_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -7713.129180418526
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -8814.364570890664
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -9000.0
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6597.445306364238
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5716.325435036882
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -9000.175927096145
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -7604.5458807197165
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -5507.776254725352
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -6290.793164426619
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -6132.681942241854
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -5605.069561026062
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -7889.858504892228
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -4644.989049923135
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -8068.031752194535
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -5601.687756452102
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5161.880950141258
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -6822.720771303871
- *id001
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -6769.430336259958
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5753.566483955992
seeds: training seed + 10000, 10 episodes
