best: &id001
  checkpoint: rl_model_1400000_steps.zip
  steps: 1400000
  team_reward: -3666.069465857122
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline_shaped
  --run logs/ddqn/ct_ddqn_baseline_shaped_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_200000_steps.zip
  steps: 200000
  team_reward: -9003.797348118747
- checkpoint: rl_model_400000_steps.zip
  steps: 400000
  team_reward: -9000.0
- checkpoint: rl_model_600000_steps.zip
  steps: 600000
  team_reward: -8987.341476725946
- checkpoint: rl_model_800000_steps.zip
  steps: 800000
  team_reward: -5725.923914007684
- checkpoint: rl_model_1000000_steps.zip
  steps: 1000000
  team_reward: -4461.578139601792
- checkpoint: rl_model_1200000_steps.zip
  steps: 1200000
  team_reward: -5370.324762908335
- *id001
- checkpoint: rl_model_1600000_steps.zip
  steps: 1600000
  team_reward: -4135.905288518583
- checkpoint: rl_model_1800000_steps.zip
  steps: 1800000
  team_reward: -8321.09467987991
- checkpoint: rl_model_2000000_steps.zip
  steps: 2000000
  team_reward: -8152.526134913876
seeds: training seed + 10000, 10 episodes
