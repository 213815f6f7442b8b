best: &id001
  checkpoint: rl_model_2800000_steps.zip
  steps: 2800000
  team_reward: -3796.0453493553227
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_nonconvex_shaped
  --run logs/ddqn/ct_ddqn_nonconvex_shaped_1 --last 20 --metric team_reward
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
  team_reward: -9453.07312165941
- checkpoint: rl_model_1200000_steps.zip
  steps: 1200000
  team_reward: -9010.11785622609
- checkpoint: rl_model_1400000_steps.zip
  steps: 1400000
  team_reward: -10015.580146371673
- checkpoint: rl_model_1600000_steps.zip
  steps: 1600000
  team_reward: -8605.077865432984
- checkpoint: rl_model_1800000_steps.zip
  steps: 1800000
  team_reward: -8185.364364462136
- checkpoint: rl_model_2000000_steps.zip
  steps: 2000000
  team_reward: -5502.702509952706
- checkpoint: rl_model_2200000_steps.zip
  steps: 2200000
  team_reward: -5565.128729647441
- checkpoint: rl_model_2400000_steps.zip
  steps: 2400000
  team_reward: -5871.439091577922
- checkpoint: rl_model_2600000_steps.zip
  steps: 2600000
  team_reward: -5633.440990348866
- *id001
- checkpoint: rl_model_3000000_steps.zip
  steps: 3000000
  team_reward: -4882.407281404531
- checkpoint: rl_model_3200000_steps.zip
  steps: 3200000
  team_reward: -7522.944155274648
- checkpoint: rl_model_3400000_steps.zip
  steps: 3400000
  team_reward: -7141.259023299461
- checkpoint: rl_model_3600000_steps.zip
  steps: 3600000
  team_reward: -6120.669049520741
- checkpoint: rl_model_3800000_steps.zip
  steps: 3800000
  team_reward: -5422.7159408472835
- checkpoint: rl_model_4000000_steps.zip
  steps: 4000000
  team_reward: -4239.1677951067
seeds: training seed + 10000, 10 episodes
