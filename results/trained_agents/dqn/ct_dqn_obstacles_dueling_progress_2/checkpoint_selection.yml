best: &id001
  checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -1744.2889781841463
command: python -m experiments.select_checkpoint --algo dqn --env ct_dqn_obstacles_dueling_progress
  --run logs/dqn/ct_dqn_obstacles_dueling_progress_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -2008.8321486235836
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -1751.522472255169
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -2244.52381748911
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -2491.7503564656845
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -2910.2256237232655
- *id001
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -2671.521780672645
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -2079.6526346397895
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -2767.349542428966
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -2378.9663750880964
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -2280.659262144153
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -1930.133150001961
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -2038.122803318312
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -2830.4480226688115
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -2694.421936726033
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -2455.749016722534
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -2033.8558749583958
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -2716.6925617899246
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -2649.582533309189
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2613.354337323547
seeds: training seed + 10000, 10 episodes
