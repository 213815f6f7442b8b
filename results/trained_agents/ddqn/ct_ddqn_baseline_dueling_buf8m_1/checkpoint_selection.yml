best: &id001
  checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -2490.6084126510377
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline_dueling_buf8m
  --run logs/ddqn/ct_ddqn_baseline_dueling_buf8m_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- *id001
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -3122.2248812513635
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -2572.743507712984
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -3527.5086181432825
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -3430.0258631666497
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -2973.3759489977556
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -3735.541956964964
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -3143.3299607239683
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -3411.0907532316937
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -3772.466457240755
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -3262.464780982003
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -3512.2131067818345
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -4468.697920158682
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4068.7008052306737
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4072.4525101849104
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -2983.8419903162944
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4312.330353424683
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -3345.325435814003
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -3231.1335380241007
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -3583.0322206047013
seeds: training seed + 10000, 10 episodes
