best: &id001
  checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -4963.743862611822
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_nonconvex_dueling_progress
  --run logs/ddqn/ct_ddqn_nonconvex_dueling_progress_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- *id001
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -5886.733217574106
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -6058.3757223139355
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6197.097054847299
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -6372.348825328845
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -6012.0161972308
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -6314.03272101493
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -6190.313587832605
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -5486.268828189484
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -5580.824858646449
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -6073.12411078674
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -6144.9829710914055
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -5831.2654214487975
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -6283.202988049139
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -5738.704394900511
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5424.4554716109515
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5213.746056687782
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -5241.06213700732
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -5465.427110286319
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5436.607704341637
seeds: training seed + 10000, 10 episodes
