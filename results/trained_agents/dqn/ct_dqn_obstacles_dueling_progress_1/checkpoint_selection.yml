best: &id001
  checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -2929.2489142739496
command: python -m experiments.select_checkpoint --algo dqn --env ct_dqn_obstacles_dueling_progress
  --run logs/dqn/ct_dqn_obstacles_dueling_progress_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -4875.164025809448
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -5205.94844885226
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -5441.138783197026
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -5059.891351354718
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -3380.143667789323
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -4392.777281035941
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -3301.2071579554695
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -4053.102070251634
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -4539.341985238989
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -3710.838041262443
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -3495.9110684839748
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -3250.619985549086
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -4756.733443802075
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4006.5512267962085
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -3675.025078003164
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -2988.2871763077587
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -2954.0221732624254
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -3178.0402678988867
- *id001
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2976.585644987776
seeds: training seed + 10000, 10 episodes
