best: &id001
  checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -1315.2208379158706
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline_dueling_progress
  --run logs/ddqn/ct_ddqn_baseline_dueling_progress_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -1718.3294031954447
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -1640.3821086900548
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -1617.191602496131
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -1503.4531513226225
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -2662.0929538181
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -1537.459657615727
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -1769.8173021901453
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -1423.2819253493847
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -1469.6310635926718
- *id001
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -1960.0062031583598
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -2477.1618907118736
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -1718.263787111547
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -1334.0517874802015
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -2705.9823990213167
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -1381.1022613659325
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -1324.2862531846833
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -1581.336877709612
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -1556.9691470348848
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2749.042868222484
seeds: training seed + 10000, 10 episodes
