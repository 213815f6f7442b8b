best: &id001
  checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -4978.0247061316595
command: python -m experiments.select_checkpoint --algo message_ddqn --env ct_msg_bonus_nonconvex
  --run logs/message_ddqn/ct_msg_bonus_nonconvex_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -8779.120655019797
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -9000.0
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -9000.0
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -8739.72166394183
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -8164.229543818296
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -9041.791192486757
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -8530.332775214116
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -8992.64256186848
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -7408.190562683862
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -9000.0
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -9000.0
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -8999.709424304208
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -9000.0
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -8432.081509352556
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -5585.108618623997
- *id001
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -6507.038335492192
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -6831.932470705395
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -8484.9657952368
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -5675.0096355284295
seeds: training seed + 10000, 10 episodes
