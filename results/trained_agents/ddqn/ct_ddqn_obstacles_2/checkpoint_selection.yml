best: &id001
  checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -3448.1563076196862
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_obstacles
  --run logs/ddqn/ct_ddqn_obstacles_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -4542.151759724608
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -4520.082584221336
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -5322.535523787487
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -4035.6427463047703
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -4753.397463697831
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -4052.0468304331453
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -5260.767538684923
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -3818.8486127817546
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -4893.2344105806715
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -6756.524531544249
- *id001
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -4210.9416075197705
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -4914.108365190079
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4425.08450217172
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4732.7866463731425
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5080.291532620607
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4403.038350489828
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4108.043971811708
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4020.2641837811943
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4765.37459965499
seeds: training seed + 10000, 10 episodes
