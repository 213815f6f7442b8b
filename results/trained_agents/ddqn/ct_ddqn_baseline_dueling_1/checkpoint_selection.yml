best: &id001
  checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -3512.5261052644105
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline_dueling
  --run logs/ddqn/ct_ddqn_baseline_dueling_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -7851.644564799326
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -4821.245966898072
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -8537.106923659996
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -8460.838382201466
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -8922.2015446925
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -6419.473308220866
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -5334.967900192894
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -7453.694069782248
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -6577.024126906143
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -4022.5026815480924
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -4411.327649399553
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -4155.3192970979635
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -3572.2958922237653
- *id001
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4573.113696926626
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -6010.604288380722
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4594.483686240491
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4128.069674971348
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -5267.831246839857
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -3940.039803156903
seeds: training seed + 10000, 10 episodes
