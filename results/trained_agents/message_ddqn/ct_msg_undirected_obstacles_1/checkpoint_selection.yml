best: &id001
  checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4575.531135103382
command: python -m experiments.select_checkpoint --algo message_ddqn --env ct_msg_undirected_obstacles
  --run logs/message_ddqn/ct_msg_undirected_obstacles_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -9528.690070696353
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -8999.87725308932
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -9242.099221511653
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -7955.803411000476
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -8454.201042170473
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -9000.0
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -5456.59294849863
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -7467.224508217187
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -7307.092057031182
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -7922.688764237569
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -9000.0
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5427.094145553948
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -8545.694478316596
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -8271.975788236485
- *id001
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5632.477437818338
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5149.150724318357
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -5766.279097226656
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -5504.579797816945
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5557.25602286804
seeds: training seed + 10000, 10 episodes
