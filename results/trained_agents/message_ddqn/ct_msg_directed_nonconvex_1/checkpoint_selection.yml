best: &id001
  checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -6158.724497174943
command: python -m experiments.select_checkpoint --algo message_ddqn --env ct_msg_directed_nonconvex
  --run logs/message_ddqn/ct_msg_directed_nonconvex_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -9000.0
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -8992.669818174754
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -9000.699982701684
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -9000.0
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -9000.0
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -9000.0
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -9000.702485415035
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -8731.783177554535
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -9006.300860708134
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -9000.0
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -8999.90027871923
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -6722.024774437254
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -6983.207016924083
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -6875.099854601174
- *id001
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -6717.554376876765
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -8770.973045739249
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -7159.46200861174
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -6990.659828326265
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -7622.333345371793
seeds: training seed + 10000, 10 episodes
