best: &id001
  checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -3077.5227983340246
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline_dueling
  --run logs/ddqn/ct_ddqn_baseline_dueling_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- *id001
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -4704.989130679905
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -3163.903369216828
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -3276.81429621346
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -3185.776399754389
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -3999.184232812924
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -5546.009331295591
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -3968.0817638677204
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -5046.825639692504
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -6143.198655948919
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -4635.4817542350265
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5199.126259048399
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -5316.3319865747135
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -3864.0794399600027
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -5025.636514236048
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -6023.730168843429
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -3324.341468182666
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4289.835097408033
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4720.785663630037
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5260.090014859355
seeds: training seed + 10000, 10 episodes
