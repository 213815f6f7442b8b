best: &id001
  checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4774.501670355023
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_nonconvex
  --run logs/ddqn/ct_ddqn_nonconvex_1 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -7468.682381870824
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -6292.724718604803
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -6177.20128909722
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -6558.036085842759
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -6413.496050020946
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -6810.611152392696
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -6609.169182639448
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -6060.893553262996
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -5618.813125195585
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -7800.251494523739
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -6439.439839333028
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5773.26790438036
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -6124.075356627842
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5666.991586306207
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -6367.698785301135
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -5590.329776572327
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -5716.136873747556
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -5179.467506022733
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4870.362483695686
- *id001
seeds: training seed + 10000, 10 episodes
