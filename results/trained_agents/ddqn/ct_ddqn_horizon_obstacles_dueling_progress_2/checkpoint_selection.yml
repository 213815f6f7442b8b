best: &id001
  checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -6386.019490660439
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_horizon_obstacles_dueling_progress
  --run logs/ddqn/ct_ddqn_horizon_obstacles_dueling_progress_2 --last 20 --metric
  team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -7371.983685123867
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -7261.71146489162
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -6661.1579590894125
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6775.260359577871
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -7198.700898082176
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -7973.593861410578
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -6754.471409168598
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -6987.87285170971
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -7244.339838555806
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -6645.62928047071
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -6766.170551755366
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -6531.69260183719
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -6860.338621290313
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -8028.867024350226
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -6816.288352088091
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -6754.889252965055
- *id001
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -6829.892428216231
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -7109.719259627665
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -7324.958728799534
seeds: training seed + 10000, 10 episodes
