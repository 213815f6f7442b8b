best: &id001
  checkpoint: rl_model_4600000_steps.zip
  steps: 4600000
  team_reward: -3505.4762959455525
command: python -m experiments.select_checkpoint --algo ddqn --env ct_ddqn_baseline_dueling_lin
  --run logs/ddqn/ct_ddqn_baseline_dueling_lin_2 --last 20 --metric team_reward
higher_is_better: true
metric: team_reward
scores:
- checkpoint: rl_model_4200000_steps.zip
  steps: 4200000
  team_reward: -3658.6896878867105
- checkpoint: rl_model_4400000_steps.zip
  steps: 4400000
  team_reward: -4713.599542502489
- *id001
- checkpoint: rl_model_4800000_steps.zip
  steps: 4800000
  team_reward: -3948.0406326585958
- checkpoint: rl_model_5000000_steps.zip
  steps: 5000000
  team_reward: -4737.920382830388
- checkpoint: rl_model_5200000_steps.zip
  steps: 5200000
  team_reward: -4602.489730183981
- checkpoint: rl_model_5400000_steps.zip
  steps: 5400000
  team_reward: -3726.643297753065
- checkpoint: rl_model_5600000_steps.zip
  steps: 5600000
  team_reward: -4720.765852059861
- checkpoint: rl_model_5800000_steps.zip
  steps: 5800000
  team_reward: -4813.32479652572
- checkpoint: rl_model_6000000_steps.zip
  steps: 6000000
  team_reward: -4694.3658291867105
- checkpoint: rl_model_6200000_steps.zip
  steps: 6200000
  team_reward: -4440.057751458171
- checkpoint: rl_model_6400000_steps.zip
  steps: 6400000
  team_reward: -4383.320502325072
- checkpoint: rl_model_6600000_steps.zip
  steps: 6600000
  team_reward: -4597.875122576842
- checkpoint: rl_model_6800000_steps.zip
  steps: 6800000
  team_reward: -4681.640181076534
- checkpoint: rl_model_7000000_steps.zip
  steps: 7000000
  team_reward: -4453.234747979404
- checkpoint: rl_model_7200000_steps.zip
  steps: 7200000
  team_reward: -4526.671016997944
- checkpoint: rl_model_7400000_steps.zip
  steps: 7400000
  team_reward: -4568.189847947953
- checkpoint: rl_model_7600000_steps.zip
  steps: 7600000
  team_reward: -4510.828982084649
- checkpoint: rl_model_7800000_steps.zip
  steps: 7800000
  team_reward: -4594.423386676046
- checkpoint: rl_model_8000000_steps.zip
  steps: 8000000
  team_reward: -4592.540469533719
seeds: training seed + 10000, 10 episodes
