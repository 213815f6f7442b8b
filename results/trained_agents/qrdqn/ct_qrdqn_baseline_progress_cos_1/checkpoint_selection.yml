best: &id001
  checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -939.9323803083025
command: python -m experiments.select_checkpoint --algo qrdqn --env ct_qrdqn_baseline_progress_cos
  --run logs/qrdqn/ct_qrdqn_baseline_progress_cos_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -1106.223564466934
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -1120.348057986864
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -1043.7694006175495
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -946.2961405701684
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -1269.6621982563752
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -1132.0738461297847
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -1011.2928285599837
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -1643.4740370379382
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -1077.7674136346584
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -1011.8063071908949
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -978.8613906427702
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -1017.2689291776936
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -1234.3825435635767
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -981.4703803325107
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -961.1875287289671
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -1067.0957859602859
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -1064.4316301540825
- *id001
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -993.7444534251679
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -974.8921918518333
seeds: training seed + 10000, 10 episodes
