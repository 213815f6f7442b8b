best: &id001
  checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -4685.937757149223
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_obstacles
  --run logs/ddqn/ct_ddqn_obstacles_3 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -5751.494719840193
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -4895.367092426926
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -4747.2239047736975
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -4817.255722843044
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -4898.352745801634
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -5116.234922093732
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -5100.949912799953
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -4778.667977573087
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -4945.909429281719
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -4818.590134685699
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -4731.11532781793
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -4772.102483027318
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -4970.971450898748
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4838.76323189866
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4890.100154327861
- *id001
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5059.951268589458
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4941.67251614123
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4802.303263583574
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4976.818083642831
seeds: training seed + 10000, 10 episodes
