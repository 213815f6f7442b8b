best: &id001
  checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -2754.832582846878
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_horizon_baseline
  --run logs/ddqn/ct_ddqn_horizon_baseline_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -5947.461340533537
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -9000.0
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -9000.0
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -9000.129622750474
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -8126.987406186742
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -4293.515366615117
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -4534.463566776866
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -9000.0
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -3267.3560164278574
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -9000.0
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -3345.0655856934814
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -9000.0
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -7822.116672825447
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4591.873673316242
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -7670.781990399603
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5319.566905808182
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -8300.188783882513
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -8860.500570915932
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -7810.401629545289
- *id001
seeds: training seed + 10000, 10 episodes
