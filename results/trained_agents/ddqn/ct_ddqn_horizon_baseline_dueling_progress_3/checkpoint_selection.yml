best: &id001
  checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -5988.23960200001
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_horizon_baseline_dueling_progress
  --run logs/ddqn/ct_ddqn_horizon_baseline_dueling_progress_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -9000.0
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -8967.885971919231
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -9000.0
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -9000.0
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -9000.0
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -9000.0
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -8729.931038895851
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -8865.112464987007
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -8279.190140878978
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -8917.275274842517
- *id001
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -8949.55860873742
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -8104.0398997482935
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -8350.662353212207
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -6978.97710671946
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -8281.387413856051
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -8692.455581835162
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -8916.84227542311
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -8553.660430598382
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -8407.037503692198
seeds: training seed + 10000, 10 episodes
