best: &id001
  checkpoint: rl_model_8000640_steps.zip
  steps: 8000640
  success: 0.4625
command: python -m experiments.select_checkpoint --algo ppo --env nav_car2_random_index_penalty
  --run logs/ppo/nav_car2_random_index_penalty_6 --n-episodes 200 --last 3
higher_is_better: true
metric: success
scores:
- checkpoint: rl_model_7000640_steps.zip
  steps: 7000640
  success: 0.34
- *id001
- checkpoint: rl_model_9000640_steps.zip
  steps: 9000640
  success: 0.42
seeds: training seed + 10000, 200 episodes
