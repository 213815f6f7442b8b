best: &id001
  checkpoint: rl_model_2600000_steps.zip
  steps: 2600000
  team_reward: -5522.367765547011
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_nonconvex_shaped_target8k
  --run logs/ddqn/ct_ddqn_nonconvex_shaped_target8k_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_200000_steps.zip
  steps: 200000
  team_reward: -9000.0
- checkpoint: rl_model_400000_steps.zip
  steps: 400000
  team_reward: -9000.0
- checkpoint: rl_model_600000_steps.zip
  steps: 600000
  team_reward: -9019.664509627064
- checkpoint: rl_model_800000_steps.zip
  steps: 800000
  team_reward: -6741.024804830175
- checkpoint: rl_model_1000000_steps.zip
  steps: 1000000
  team_reward: -8883.544371168955
- checkpoint: rl_model_1200000_steps.zip
  steps: 1200000
  team_reward: -9000.0
- checkpoint: rl_model_1400000_steps.zip
  steps: 1400000
  team_reward: -8968.893351812654
- checkpoint: rl_model_1600000_steps.zip
  steps: 1600000
  team_reward: -9000.0
- checkpoint: rl_model_1800000_steps.zip
  steps: 1800000
  team_reward: -9000.0
- checkpoint: rl_model_2000000_steps.zip
  steps: 2000000
  team_reward: -9000.0
- checkpoint: rl_model_2200000_steps.zip
  steps: 2200000
  team_reward: -9000.0
- checkpoint: rl_model_2400000_steps.zip
  steps: 2400000
  team_reward: -8604.942784223802
- *id001
- checkpoint: rl_model_2800000_steps.zip
  steps: 2800000
  team_reward: -8901.459065357576
- checkpoint: rl_model_3000000_steps.zip
  steps: 3000000
  team_reward: -9000.0
- checkpoint: rl_model_3200000_steps.zip
  steps: 3200000
  team_reward: -9000.0
- checkpoint: rl_model_3400000_steps.zip
  steps: 3400000
  team_reward: -8395.809078623668
- checkpoint: rl_model_3600000_steps.zip
  steps: 3600000
  team_reward: -8888.675686851662
- checkpoint: rl_model_3800000_steps.zip
  steps: 3800000
  team_reward: -9000.0
- checkpoint: rl_model_4000000_steps.zip
  steps: 4000000
  team_reward: -8579.312939344432
seeds: training seed + 10000, 10 episodes
