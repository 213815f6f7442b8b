best: &id001
  checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -984.7155287627918
command: python -m experiments.select_checkpoint --algo dqn --env ct_dqn_baseline_dueling_progress_cos
  --run logs/dqn/ct_dqn_baseline_dueling_progress_cos_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -1092.8692066374394
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -1643.879754126821
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -1038.3325968065396
- *id001
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -985.0642492956882
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -989.4280027305792
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -1066.5718985255064
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -1039.6519174907485
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -1006.7608638220415
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -1071.4208485185538
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -1058.3005017677326
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -1087.2541863436932
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -1093.067199058111
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -1079.927136305094
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -1085.2905283084085
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -1094.9163995186786
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -1083.799678902445
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -1126.692991961137
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -1179.4692785952484
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -1182.6328384592266
seeds: training seed + 10000, 10 episodes
