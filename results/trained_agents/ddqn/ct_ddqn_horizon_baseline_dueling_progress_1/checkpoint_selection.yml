best: &id001
  checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -1247.8283955150919
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_horizon_baseline_dueling_progress
  --run logs/ddqn/ct_ddqn_horizon_baseline_dueling_progress_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -1849.6320033565892
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -4341.717343638649
- *id001
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -2121.3784559008586
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -1661.8742013132446
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -3706.7740070226073
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -8280.670591954782
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -2615.7145082454454
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -2827.249383944612
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -3410.609691489821
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -4865.485905323412
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -7675.989492681753
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -3721.9243138313295
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -3604.767267898203
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -3403.351317915082
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -2593.152240430533
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -2244.585583072063
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -2630.958381458479
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -3046.484418178528
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2757.295067600195
seeds: training seed + 10000, 10 episodes
