best: &id001
  checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -4889.488729254199
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_nstep_obstacles
  --run logs/ddqn/ct_ddqn_nstep_obstacles_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -5487.337538700629
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -8998.348092557271
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -9000.0
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -8428.952177649448
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -8811.203896239516
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -6812.286831616878
- *id001
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -5293.554316476811
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -7722.478148819793
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -5499.316281651258
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -6909.577730307274
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5182.912363954885
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -5250.55830931603
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5069.326383082786
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -5727.8338207660645
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5843.848016155683
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -6816.691998085505
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -7056.214093652697
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4949.264571169135
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5538.398767683606
seeds: training seed + 10000, 10 episodes
