best: &id001
  checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -5969.074414044886
command: python -m experiments.select_checkpoint --algo message_ddqn --env ct_msg_directed_obstacles
  --run logs/message_ddqn/ct_msg_directed_obstacles_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -6636.922959328078
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -8790.679420331591
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -8487.41253253255
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -8900.978543830714
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -8654.210790778903
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -6784.608748002938
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -8769.247139001947
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -6016.973418029638
- *id001
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -9013.308211643574
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -8772.22238667605
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -8007.496714909008
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -6279.330998024041
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -6411.363191787072
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -8903.457310265923
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -8069.069410166335
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -7215.048760360197
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -6454.785638145034
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -7542.9260297022975
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -8821.941499993927
seeds: training seed + 10000, 10 episodes
