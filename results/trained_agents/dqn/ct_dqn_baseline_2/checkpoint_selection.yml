best: &id001
  checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -4540.438141878063
command: python -m experiments.select_checkpoint --algo dqn --env ct_dqn_baseline
  --run logs/dqn/ct_dqn_baseline_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -4971.141268336778
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -8447.945660405032
- checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -5101.01765990555
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -4555.15970464289
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -4604.260209805924
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -4764.877902426845
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -4748.10870709889
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -5054.483637002465
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -4590.880443690651
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -4769.966862064422
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -5241.182112398935
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -5147.943452951336
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -6053.715692684817
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -5304.198995321511
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4590.55051886344
- *id001
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4617.66032145864
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4716.994480183263
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4799.511285245821
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4559.700782997974
seeds: training seed + 10000, 10 episodes
