best: &id001
  checkpoint: rl_model_2800000_steps.zip
  steps: 2800000
  team_reward: -8965.880075849616
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_nonconvex_shaped_nstep10
  --run logs/ddqn/ct_ddqn_nonconvex_shaped_nstep10_1 --last 20 --metric team_reward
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
  team_reward: -9000.0
- checkpoint: rl_model_800000_steps.zip
  steps: 800000
  team_reward: -9000.0
- checkpoint: rl_model_1000000_steps.zip
  steps: 1000000
  team_reward: -9000.0
- checkpoint: rl_model_1200000_steps.zip
  steps: 1200000
  team_reward: -9000.0
- checkpoint: rl_model_1400000_steps.zip
  steps: 1400000
  team_reward: -9000.0
- checkpoint: rl_model_1600000_steps.zip
  steps: 1600000
  team_reward: -9000.0
- checkpoint: rl_model_1800000_steps.zip
  steps: 1800000
  team_reward: -8979.414789095903
- checkpoint: rl_model_2000000_steps.zip
  steps: 2000000
  team_reward: -9000.0
- checkpoint: rl_model_2200000_steps.zip
  steps: 2200000
  team_reward: -9000.0
- checkpoint: rl_model_2400000_steps.zip
  steps: 2400000
  team_reward: -9000.0
- checkpoint: rl_model_2600000_steps.zip
  steps: 2600000
  team_reward: -9000.0
- *id001
- checkpoint: rl_model_3000000_steps.zip
  steps: 3000000
  team_reward: -9000.0
- checkpoint: rl_model_3200000_steps.zip
  steps: 3200000
  team_reward: -9000.0
- checkpoint: rl_model_3400000_steps.zip
  steps: 3400000
  team_reward: -9000.0
- checkpoint: rl_model_3600000_steps.zip
  steps: 3600000
  team_reward: -9000.0
- checkpoint: rl_model_3800000_steps.zip
  steps: 3800000
  team_reward: -9000.0
- checkpoint: rl_model_4000000_steps.zip
  steps: 4000000
  team_reward: -9000.0
seeds: training seed + 10000, 10 episodes
