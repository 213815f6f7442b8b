best: &id001
  checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -3621.733190283433
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline_dueling_lin
  --run logs/ddqn/ct_ddqn_baseline_dueling_lin_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -5111.441627035125
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -4920.35708058863
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -5271.394062118056
- *id001
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -5741.2743206902105
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -4977.487473177037
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -3815.7138250874696
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -4114.419448173008
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -5621.73553492423
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -4339.445036392063
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -4029.306885338278
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -4237.200792719471
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -4231.2203716456925
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4770.554662133279
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4608.503228269035
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -4976.164813310069
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4473.748657425784
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -5128.019969111305
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4668.849428946723
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4435.667473638978
seeds: training seed + 10000, 10 episodes
