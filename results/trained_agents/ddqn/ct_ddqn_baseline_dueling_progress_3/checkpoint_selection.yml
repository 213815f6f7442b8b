best: &id001
  checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -1599.1087408994968
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline_dueling_progress
  --run logs/ddqn/ct_ddqn_baseline_dueling_progress_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -3192.7981720768134
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -2646.516408717728
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -2876.1262610754166
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -2915.748984440293
- *id001
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -1949.081829349428
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -1947.6241073286783
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -1872.813037701923
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -1778.135235326366
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -1739.4281735950456
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -1897.2193324681077
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -2050.5780642193286
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -1804.7099939219438
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -1804.774115759378
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -2517.4685241546367
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -1674.3225519007315
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -1744.3525228807157
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -1733.4317800716458
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -1954.2241051161357
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2531.7878737753717
seeds: training seed + 10000, 10 episodes
