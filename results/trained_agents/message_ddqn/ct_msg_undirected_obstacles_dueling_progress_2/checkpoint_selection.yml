best: &id001
  checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -7312.851009809563
command: python -m experiments.select_checkpoint --algo message_ddqn --env ct_msg_undirected_obstacles_dueling_progress
  --run logs/message_ddqn/ct_msg_undirected_obstacles_dueling_progress_2 --last 20
  --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -8930.376428608693
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -9000.0
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -9000.0
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -8999.948153454114
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -8870.671125263723
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -8786.042717547754
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -8981.060096379986
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -9000.0
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -8997.977549408713
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -8991.309156058696
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -8958.88398127559
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -8672.744823970139
- *id001
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -8927.775405274862
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -8977.526468839093
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -8918.669158158142
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -8380.035383386803
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -8351.26036605114
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -8675.959204153201
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -9000.0
seeds: training seed + 10000, 10 episodes
