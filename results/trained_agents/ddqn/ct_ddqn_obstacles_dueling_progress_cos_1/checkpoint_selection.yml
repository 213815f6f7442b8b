best: &id001
  checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -2062.935124129475
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_obstacles_dueling_progress_cos
  --run logs/ddqn/ct_ddqn_obstacles_dueling_progress_cos_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -3322.478935840645
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -2759.340196241568
- *id001
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -3351.5762703555206
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -2410.2736492117147
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -3042.5823037042146
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -3175.970662268574
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -3021.4710610737675
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -3346.9628865388936
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -2782.268525424853
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -2893.9233807293795
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -2996.749544953399
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -2864.1386455334496
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -3098.529414998651
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -2576.7107826209503
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -2982.9476621767635
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -2796.58773082536
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -3225.681928521407
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -2491.7986314649997
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2376.0035812983383
seeds: training seed + 10000, 10 episodes
