best: &id001
  checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -4747.408132832728
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_nonconvex_dueling_progress
  --run logs/ddqn/ct_ddqn_nonconvex_dueling_progress_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -5610.185449162211
- *id001
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -5740.289869525101
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6168.764728146545
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5219.349993820962
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -5325.915049577235
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -6310.076407631949
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -5840.136482605036
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -6139.233156904113
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -6145.892275507756
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -5906.60609149889
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -6308.425904437517
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -6226.172247493708
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -7034.711830579807
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -7263.859863209058
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -6390.531003839182
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -6729.204809151791
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -7258.8421795873
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -7384.9557248222945
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -6551.70936425244
seeds: training seed + 10000, 10 episodes
